// `ponder check-env`: an environment checked the way Ponder relies on it,
// through the Environment interface and the registry only, so a built-in
// environment, a plugin (envs/plugin_environment.h) or any other kind the
// registry makes is checked alike.
//
//   PONDER_ASSIGN_OR_RETURN(EnvCheckReport report,
//                           CheckEnvironment({"plugin:./catch.so", {}}, {}));
//   std::fputs(report.Text().c_str(), stdout);
//   return report.passed() ? 0 : 1;
//
// The checks, each named in the report with the first fault it found:
// - description: the environment built has the sizes and time limit that
//   DescribeEnvironment gives (what the learner believes without building).
// - reset_deterministic: reset(seed) and the same actions give bit-identical
//   observations, rewards and ends, twice in one instance and once in a
//   fresh one.
// - save_restore_exact: random rollouts replayed from their restored
//   snapshots, in the same instance (moved elsewhere first) and in another
//   one (as the search restores the real environment's states into its
//   model), are bit-identical to the originals.
// - observation_bounds, reward_range: every observation and reward seen lies
//   inside the declared bounds and range.
// - time_limit: no episode outlives the time limit, one that reaches it is
//   truncated exactly there (also with --time_limit=3), and a step after an
//   episode's end is refused.
// Then the costs: medians of step, save and restore times, and the bytes a
// snapshot holds (what the search tree keeps per node).
#ifndef PONDER_ENVS_ENV_CHECK_H_
#define PONDER_ENVS_ENV_CHECK_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/env_config.h"
#include "envs/environment.h"

namespace ponder {

struct EnvCheckOptions {
  uint64_t seed = 1;         // the first rollout's seed; then seed + 1, ...
  int episodes = 8;          // random rollouts per check
  int timing_batches = 101;  // batches of operations per cost median
};

struct EnvCheck {
  std::string name;  // e.g. "save_restore_exact"
  bool passed = false;
  std::string detail;  // what held, or the first fault found
};

struct EnvCosts {
  double step_s = 0.0;  // medians, seconds per operation
  double save_s = 0.0;
  double restore_s = 0.0;
  size_t snapshot_bytes = 0;  // Snapshot::MemoryBytes() mid-episode
};

struct EnvCheckReport {
  std::string env;        // the configuration, EnvConfig::Canonical()
  std::string file_hash;  // EnvironmentFileHash; empty for a built-in
  EnvSpec spec;
  std::vector<EnvCheck> checks;
  std::optional<EnvCosts> costs;  // unset if an operation failed
  std::string costs_error;        // why they are unset

  bool passed() const;
  // What `ponder check-env` prints: one line per check, then the costs.
  std::string Text() const;
};

// Fails only when the environment cannot be described or built (the
// registry's error); every fault found after that is a failed check.
absl::StatusOr<EnvCheckReport> CheckEnvironment(const EnvConfig& config,
                                                const EnvCheckOptions& options);

}  // namespace ponder

#endif  // PONDER_ENVS_ENV_CHECK_H_
