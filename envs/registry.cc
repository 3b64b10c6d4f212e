#include "envs/registry.h"

#include <algorithm>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/status_macros.h"
#include "envs/acrobot.h"
#include "envs/cartpole.h"
#include "envs/mountaincar.h"
#include "envs/racecar.h"

namespace ponder {
namespace {

using Factory =
    absl::StatusOr<std::unique_ptr<Environment>> (*)(const EnvConfig&);
using Description = absl::StatusOr<EnvSpec> (*)(const EnvConfig&);

struct Entry {
  const char* name;
  Factory make;
  Description describe;
};

// Each factory and description checks its own options (see envs/options.h).
constexpr Entry kEnvironments[] = {
    {"acrobot", &MakeAcrobot, &DescribeAcrobot},
    {"cartpole", &MakeCartPole, &DescribeCartPole},
    {"mountaincar", &MakeMountainCar, &DescribeMountainCar},
    {"racecar", &MakeRaceCar, &DescribeRaceCar},
};

absl::StatusOr<const Entry*> Find(const std::string& name) {
  for (const Entry& entry : kEnvironments) {
    if (name == entry.name) return &entry;
  }
  return absl::InvalidArgumentError(
      absl::StrCat("unknown environment '", name,
                   "' (known: ", absl::StrJoin(EnvironmentNames(), ", "), ")"));
}

}  // namespace

absl::StatusOr<std::unique_ptr<Environment>> MakeEnvironment(
    const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(const Entry* entry, Find(config.name));
  return entry->make(config);
}

absl::StatusOr<EnvSpec> DescribeEnvironment(const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(const Entry* entry, Find(config.name));
  return entry->describe(config);
}

std::vector<std::string> EnvironmentNames() {
  std::vector<std::string> names;
  for (const Entry& entry : kEnvironments) names.emplace_back(entry.name);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace ponder
