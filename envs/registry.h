// Creates environments by name with string options.
//
//   EnvConfig config{"mountaincar", {{"reward", "classic"}}};
//   absl::StatusOr<std::unique_ptr<Environment>> env = MakeEnvironment(config);
//
// Known names: cartpole, mountaincar, racecar. Options (all optional):
//   time_limit=N       steps; cartpole 200 (v0) or e.g. 500 (v1); mountaincar
//                      200; racecar 20 with episode=paper.
//   reward=paper|classic       mountaincar only; default paper.
//   episode=paper|upstream     racecar only; default paper.
// An unknown name, an option that does not apply to the environment, or a
// value out of range is an InvalidArgument error naming it.
#ifndef PONDER_ENVS_REGISTRY_H_
#define PONDER_ENVS_REGISTRY_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/env_config.h"
#include "envs/environment.h"

namespace ponder {

absl::StatusOr<std::unique_ptr<Environment>> MakeEnvironment(
    const EnvConfig& config);

// Names MakeEnvironment accepts, sorted.
std::vector<std::string> EnvironmentNames();

}  // namespace ponder

#endif  // PONDER_ENVS_REGISTRY_H_
