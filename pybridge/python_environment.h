// Environments written in Python: `--env=python:FILE.py:CLASS` or
// `python:MODULE:CLASS`, a class that follows Gymnasium's Env API by duck
// typing (Gymnasium itself is not needed), run in the embedded interpreter
// (pybridge/interpreter.h):
//
//   reset(seed=None) -> (obs, info)     step(action) -> (obs, reward,
//   action_space.n                        terminated, truncated, info)
//   observation_space.shape, .low, .high (one dimension)
//   reward_range (optional), a time limit (spec.max_episode_steps,
//   max_episode_steps or time_limit; or --time_limit)
//   get_state() / set_state(state) (optional; else copy.deepcopy)
//   reset_to(state) -> (obs, info) (optional: ponder rollout --init_state)
//
// The class is instantiated without arguments. Snapshots hold what
// get_state() returns, or a deep copy of the whole environment (as the
// paper's code did), with the observation and step count. A Python
// exception becomes an Unknown error naming the call and the exception
// ("step(1) raised ValueError: ... (env.py:12)"); a malformed return an
// InvalidArgument one. An environment that failed stays failed: every later
// Step, Restore and ResetTo returns that first error, and its snapshots
// carry it, so that a failing Reset or Save (which return no status) is
// reported by the next call that can.
//
// Only what links ponder_pybridge links libpython; it registers the loader:
//
//   RegisterPythonEnvironments();
//   MakeEnvironment({"python:tests/pybridge/cartpole_env.py:CartPole", {}});
#ifndef PONDER_PYBRIDGE_PYTHON_ENVIRONMENT_H_
#define PONDER_PYBRIDGE_PYTHON_ENVIRONMENT_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "common/env_config.h"
#include "envs/cartpole.h"
#include "envs/env_registration.h"
#include "envs/environment.h"

namespace ponder {

// The loader's factory and description; the one option is time_limit.
absl::StatusOr<std::unique_ptr<Environment>> MakePythonEnvironment(
    const EnvConfig& config);
absl::StatusOr<EnvSpec> DescribePythonEnvironment(const EnvConfig& config);
// The content hash of FILE.py (16 hex digits), an agreed setting as a
// plugin's is (--env_file_hash); empty for python:MODULE:CLASS.
absl::StatusOr<std::string> PythonFileHash(const EnvConfig& config);

// A Python environment's exploration schedule, unless the run sets one, is
// CartPole's: the paper has none for it.
inline constexpr EnvRegistration kPythonRegistration = {
    .name = "python",
    .state_layout = "the values the class's reset_to(state) takes",
    .paper_exploration = kCartPoleRegistration.paper_exploration,
    .make = &MakePythonEnvironment,
    .describe = &DescribePythonEnvironment,
    .file_hash = &PythonFileHash};

// Registers the loader of "python:..." names with envs/registry.h.
void RegisterPythonEnvironments();

}  // namespace ponder

#endif  // PONDER_PYBRIDGE_PYTHON_ENVIRONMENT_H_
