// Creates environments by name with string options, or describes the one
// that would be created without building it.
//
//   EnvConfig config{"mountaincar", {{"reward", "classic"}}};
//   absl::StatusOr<std::unique_ptr<Environment>> env = MakeEnvironment(config);
//   absl::StatusOr<EnvSpec> spec = DescribeEnvironment(config);  // {2, 3, 200}
//
// The known names are EnvironmentNames(); each environment's header lists
// its options (all optional) beside its registration
// (envs/env_registration.h). An unknown name, an option that does not apply
// to the environment, or a value out of range is an InvalidArgument error
// naming it; both functions check options the same way and fail with the
// same error.
//
// Adding an environment: its files, with its registration, one line in
// registry.cc's list and its source in envs/CMakeLists.txt. A name
// "plugin:PATH" is an environment loaded from a C plugin
// (envs/plugin_environment.h); FindEnvironment gives every plugin one
// registration, which Environments() does not list.
//
// Other environments from outside Ponder are named "PREFIX:WHAT"
// (python:FILE.py:CLASS): a loader, an EnvRegistration named PREFIX, makes
// and describes every name that starts with "PREFIX:". Its library
// registers it once at start, before any lookup (the `ponder` binary's main
// does), so that only what needs it links it:
//
//   RegisterEnvironmentLoader(&kPythonRegistration);
//   MakeEnvironment({"python:tests/pybridge/cartpole_env.py:CartPole", {}});
#ifndef PONDER_ENVS_REGISTRY_H_
#define PONDER_ENVS_REGISTRY_H_

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "common/env_config.h"
#include "envs/env_registration.h"
#include "envs/environment.h"

namespace ponder {

absl::StatusOr<std::unique_ptr<Environment>> MakeEnvironment(
    const EnvConfig& config);

// The observation size, number of actions and time limit of the environment
// MakeEnvironment(config) would build. Cheap: builds nothing (a RaceCar
// would set up a physics world).
absl::StatusOr<EnvSpec> DescribeEnvironment(const EnvConfig& config);

// The content hash of the file the environment is loaded from (a plugin's
// library, envs/plugin_environment.h); empty for a built-in environment.
absl::StatusOr<std::string> EnvironmentFileHash(const EnvConfig& config);

// Every built-in registration, sorted by name.
const std::vector<const EnvRegistration*>& Environments();
// The registration called `name`, or the loader of its prefix;
// InvalidArgument listing the known names and prefixes otherwise.
absl::StatusOr<const EnvRegistration*> FindEnvironment(std::string_view name);
// Names of the built-in environments, sorted.
std::vector<std::string> EnvironmentNames();

// Adds a loader for the names "loader->name:...". Not thread-safe: call it
// before the first lookup. Registering the same loader again does nothing.
void RegisterEnvironmentLoader(const EnvRegistration* loader);

}  // namespace ponder

#endif  // PONDER_ENVS_REGISTRY_H_
