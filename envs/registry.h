// Creates environments by name with string options, or describes the one
// that would be created without building it.
//
//   EnvConfig config{"mountaincar", {{"reward", "classic"}}};
//   absl::StatusOr<std::unique_ptr<Environment>> env = MakeEnvironment(config);
//   absl::StatusOr<EnvSpec> spec = DescribeEnvironment(config);  // {2, 3, 200}
//
// Known names: cartpole, mountaincar, racecar. Options (all optional):
//   time_limit=N       steps; cartpole 200 (v0) or e.g. 500 (v1); mountaincar
//                      200; racecar 20 with episode=paper.
//   reward=paper|classic       mountaincar only; default paper.
//   episode=paper|upstream     racecar only; default paper.
// An unknown name, an option that does not apply to the environment, or a
// value out of range is an InvalidArgument error naming it; both functions
// check options the same way and fail with the same error.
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

// The observation size, number of actions and time limit of the environment
// MakeEnvironment(config) would build. Cheap: builds nothing (a RaceCar
// would set up a physics world).
absl::StatusOr<EnvSpec> DescribeEnvironment(const EnvConfig& config);

// Names MakeEnvironment accepts, sorted.
std::vector<std::string> EnvironmentNames();

}  // namespace ponder

#endif  // PONDER_ENVS_REGISTRY_H_
