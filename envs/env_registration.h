// What an environment declares once, in its own header: its name, its
// factory and description (each of which checks its options, envs/options.h),
// the layout of the state `ponder rollout --init_state` takes, and the
// paper's exploration schedule for it. The registry (envs/registry.h) lists
// every registration; settings' help, `ponder rollout`'s help, the paper's
// defaults (experiment/paper_defaults.h) and the fuzz configurations read
// them from there.
//
//   inline constexpr EnvRegistration kCartPoleRegistration = {
//       .name = "cartpole",
//       .state_layout = "x,x_dot,theta,theta_dot",
//       .paper_exploration = {.c_start = 0.8, .c_end = 0.05,
//                             .c_decay_steps = 500},
//       .make = &MakeCartPole,
//       .describe = &DescribeCartPole};
#ifndef PONDER_ENVS_ENV_REGISTRATION_H_
#define PONDER_ENVS_ENV_REGISTRATION_H_

#include <cstdint>
#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "common/env_config.h"
#include "envs/environment.h"

namespace ponder {

// The exploration constant c: linear from c_start to c_end over
// c_decay_steps real steps (mcts/exploration.h holds it as a schedule).
struct ExplorationDefaults {
  double c_start = 0.0;
  double c_end = 0.0;
  int64_t c_decay_steps = 0;
};

struct EnvRegistration {
  const char* name;
  // The fields of Restore's state as `ponder rollout --init_state` gives
  // them, e.g. "position,velocity".
  const char* state_layout;
  // The schedule of c the paper's code uses for this environment.
  ExplorationDefaults paper_exploration;
  absl::StatusOr<std::unique_ptr<Environment>> (*make)(const EnvConfig&);
  // The observation size, actions and time limit make() would give, without
  // building anything.
  absl::StatusOr<EnvSpec> (*describe)(const EnvConfig&);
  // The content hash of the file the environment is loaded from (a plugin's
  // library), which an actor and its learner must agree on
  // (--env_file_hash); null for the built-in environments.
  absl::StatusOr<std::string> (*file_hash)(const EnvConfig&) = nullptr;
};

}  // namespace ponder

#endif  // PONDER_ENVS_ENV_REGISTRATION_H_
