#include "envs/registry.h"

#include <algorithm>
#include <cstring>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/status_macros.h"
#include "envs/acrobot.h"
#include "envs/cartpole.h"
#include "envs/mountaincar.h"
#include "envs/plugin_environment.h"
#include "envs/racecar.h"

namespace ponder {

const std::vector<const EnvRegistration*>& Environments() {
  static const auto* const environments = [] {
    auto* list = new std::vector<const EnvRegistration*>{
        &kAcrobotRegistration,
        &kCartPoleRegistration,
        &kMountainCarRegistration,
        &kRaceCarRegistration,
    };
    std::sort(list->begin(), list->end(),
              [](const EnvRegistration* a, const EnvRegistration* b) {
                return std::strcmp(a->name, b->name) < 0;
              });
    return list;
  }();
  return *environments;
}

namespace {

std::vector<const EnvRegistration*>& Loaders() {
  static auto* const loaders = new std::vector<const EnvRegistration*>;
  return *loaders;
}

}  // namespace

void RegisterEnvironmentLoader(const EnvRegistration* loader) {
  if (std::find(Loaders().begin(), Loaders().end(), loader) == Loaders().end())
    Loaders().push_back(loader);
}

absl::StatusOr<const EnvRegistration*> FindEnvironment(std::string_view name) {
  if (IsPluginName(name)) return &kPluginRegistration;
  for (const EnvRegistration* environment : Environments()) {
    if (name == environment->name) return environment;
  }
  std::vector<std::string> known = EnvironmentNames();
  known.push_back("plugin:PATH");
  for (const EnvRegistration* loader : Loaders()) {
    const std::string prefix = absl::StrCat(loader->name, ":");
    if (name.starts_with(prefix)) return loader;
    known.push_back(absl::StrCat(prefix, "..."));
  }
  return absl::InvalidArgumentError(
      absl::StrCat("unknown environment '", std::string(name),
                   "' (known: ", absl::StrJoin(known, ", "), ")"));
}

absl::StatusOr<std::unique_ptr<Environment>> MakeEnvironment(
    const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(const EnvRegistration* environment,
                          FindEnvironment(config.name));
  return environment->make(config);
}

absl::StatusOr<EnvSpec> DescribeEnvironment(const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(const EnvRegistration* environment,
                          FindEnvironment(config.name));
  return environment->describe(config);
}

absl::StatusOr<std::string> EnvironmentFileHash(const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(const EnvRegistration* environment,
                          FindEnvironment(config.name));
  if (environment->file_hash == nullptr) return std::string();
  return environment->file_hash(config);
}

std::vector<std::string> EnvironmentNames() {
  std::vector<std::string> names;
  for (const EnvRegistration* environment : Environments()) {
    names.emplace_back(environment->name);
  }
  return names;
}

}  // namespace ponder
