#include "sweepdir/sweep_records.h"

#include <cstdint>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "settings/experiment_settings.h"
#include "common/status_macros.h"
#include "planning/planning_rules.h"

namespace ponder {

std::string SweepRun::Name() const {
  if (n_mcts == 0) return absl::StrCat(planning, "-s", seed);
  const std::string name = absl::StrCat("n", n_mcts, "-s", seed);
  return planning == kFixedPlanning ? name : absl::StrCat(planning, "-", name);
}

absl::StatusOr<ExperimentConfig> SweepRun::ConfigFrom(
    const ExperimentConfig& base) const {
  ExperimentConfig config = base;
  if (n_mcts > 0) config.n_mcts = n_mcts;
  config.seed = static_cast<uint64_t>(seed);
  if (absl::Status applied =
          ApplySettingTexts({{"planning", planning}}, &config);
      !applied.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("--planning=", planning, ": this binary cannot run it (",
                     applied.message(), ")"));
  }
  return config;
}

std::vector<SweepRun> SweepConfig::Runs() const {
  std::vector<SweepRun> runs;
  for (const std::string& rule : planning) {
    const RuleRegistration* registration = FindPlanningRule(rule);
    if (registration != nullptr && !registration->uses_n_mcts) {
      for (int seed = 1; seed <= seeds; ++seed) {
        runs.push_back({.n_mcts = 0, .seed = seed, .planning = rule});
      }
      continue;
    }
    for (int n : n_mcts) {
      for (int seed = 1; seed <= seeds; ++seed) {
        runs.push_back({.n_mcts = n, .seed = seed, .planning = rule});
      }
    }
  }
  return runs;
}

std::vector<std::string> SweepConfig::SettingArgs() const {
  std::vector<std::string> args;
  for (const auto& [name, value] : settings) {
    args.push_back(absl::StrCat("--", name, "=", value));
  }
  return args;
}

Json SweepConfig::ToJson() const {
  return {{"n_mcts", n_mcts},
          {"seeds", seeds},
          {"planning", planning},
          {"settings", settings}};
}

absl::StatusOr<SweepConfig> SweepConfig::FromJson(const Json& json) {
  SweepConfig spec;
  PONDER_ASSIGN_OR_RETURN(const Json* grid, JsonGetArray(json, "n_mcts"));
  for (const Json& n : *grid) {
    const int value = JsonAs<int>(n, "n_mcts").value_or(0);
    if (value < 1) {
      return absl::InvalidArgumentError("'n_mcts' must hold integers >= 1");
    }
    spec.n_mcts.push_back(value);
  }
  PONDER_ASSIGN_OR_RETURN(spec.seeds, JsonGet<int>(json, "seeds"));
  if (json.contains("planning")) {
    PONDER_ASSIGN_OR_RETURN(const Json* rules, JsonGetArray(json, "planning"));
    spec.planning.clear();
    for (const Json& rule : *rules) {
      PONDER_ASSIGN_OR_RETURN(std::string name,
                              JsonAs<std::string>(rule, "'planning'"));
      spec.planning.push_back(std::move(name));
    }
  }
  PONDER_ASSIGN_OR_RETURN(const Json* shared, JsonGetObject(json, "settings"));
  for (const auto& [name, value] : shared->items()) {
    if (!value.is_string()) {
      return absl::InvalidArgumentError(
          absl::StrCat("setting '", name, "' is not a string"));
    }
    spec.settings[name] = value.get<std::string>();
  }
  return spec;
}

}  // namespace ponder
