#include "envs/registry.h"

#include <algorithm>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "envs/cartpole.h"
#include "envs/mountaincar.h"
#include "envs/racecar.h"

namespace ponder {
namespace {

using Factory =
    absl::StatusOr<std::unique_ptr<Environment>> (*)(const EnvConfig&);

struct Entry {
  const char* name;
  Factory make;
};

// Each factory checks its own options (see envs/options.h).
constexpr Entry kEnvironments[] = {
    {"cartpole", &MakeCartPole},
    {"mountaincar", &MakeMountainCar},
    {"racecar", &MakeRaceCar},
};

}  // namespace

absl::StatusOr<std::unique_ptr<Environment>> MakeEnvironment(
    const EnvConfig& config) {
  for (const Entry& entry : kEnvironments) {
    if (config.name == entry.name) return entry.make(config);
  }
  return absl::InvalidArgumentError(
      absl::StrCat("unknown environment '", config.name,
                   "' (known: ", absl::StrJoin(EnvironmentNames(), ", "), ")"));
}

std::vector<std::string> EnvironmentNames() {
  std::vector<std::string> names;
  for (const Entry& entry : kEnvironments) names.emplace_back(entry.name);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace ponder
