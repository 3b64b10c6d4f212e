#include "sweepdir/sweep_records.h"

#include <algorithm>
#include <cstdint>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "common/status_macros.h"
#include "planning/planning_rules.h"
#include "settings/experiment_settings.h"

namespace ponder {
namespace {

// `text` as part of a file name: characters other than letters, digits and
// ._+- as %XX, so that no value makes a path, a hidden file or a comma in
// sweep.csv's `dir`.
std::string FileNamePart(const std::string& text) {
  std::string part;
  for (const char c : text) {
    if (absl::ascii_isalnum(c) || c == '.' || c == '_' || c == '+' ||
        c == '-') {
      part += c;
    } else {
      absl::StrAppendFormat(&part, "%%%02X", static_cast<unsigned char>(c));
    }
  }
  return part;
}

// Every combination of the axes' values, in the grid order.
std::vector<SweepSettings> AxisCombinations(
    const std::map<std::string, std::vector<std::string>>& grid) {
  std::vector<SweepSettings> combinations = {{}};
  // From the last axis to the first, each one's values outside the
  // combinations made so far: the first axis varies slowest.
  for (auto axis = grid.rbegin(); axis != grid.rend(); ++axis) {
    std::vector<SweepSettings> crossed;
    for (const std::string& value : axis->second) {
      for (const SweepSettings& rest : combinations) {
        SweepSettings combination = rest;
        combination[axis->first] = value;
        crossed.push_back(std::move(combination));
      }
    }
    combinations = std::move(crossed);
  }
  return combinations;
}

absl::StatusOr<std::vector<int>> PositiveInts(const Json& json,
                                              const std::string& key) {
  if (!json.is_array()) {
    return absl::InvalidArgumentError(
        absl::StrCat("'", key, "' must be a list of integers >= 1"));
  }
  std::vector<int> values;
  for (const Json& item : json) {
    const int value = JsonAs<int>(item, key).value_or(0);
    if (value < 1) {
      return absl::InvalidArgumentError(
          absl::StrCat("'", key, "' must hold integers >= 1"));
    }
    values.push_back(value);
  }
  return values;
}

}  // namespace

std::vector<int> SeedRange(int first, int last) {
  std::vector<int> seeds;
  for (int seed = first; seed <= last; ++seed) seeds.push_back(seed);
  return seeds;
}

std::string SweepRun::Name() const {
  std::string prefix;
  for (const auto& [name, value] : axes) {
    absl::StrAppend(&prefix, name, "=", FileNamePart(value), "_");
  }
  if (n_mcts == 0) return absl::StrCat(prefix, planning, "-s", seed);
  const std::string name = absl::StrCat("n", n_mcts, "-s", seed);
  return planning == kFixedPlanning ? absl::StrCat(prefix, name)
                                    : absl::StrCat(prefix, planning, "-", name);
}

absl::StatusOr<ExperimentConfig> SweepRun::ConfigFrom(
    const ExperimentConfig& base) const {
  ExperimentConfig config = base;
  if (absl::Status applied = ApplySettingTexts(axes, &config); !applied.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--grid: this binary cannot set it (", applied.message(), ")"));
  }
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
  for (const SweepSettings& axes : AxisCombinations(grid)) {
    for (const std::string& rule : planning) {
      const RuleRegistration* registration = FindPlanningRule(rule);
      const std::vector<int> own_traces = {0};
      const std::vector<int>& budgets =
          registration != nullptr && !registration->uses_n_mcts ? own_traces
                                                                : NmctsOf(rule);
      for (int n : budgets) {
        for (int seed : seeds) {
          runs.push_back(
              {.n_mcts = n, .seed = seed, .planning = rule, .axes = axes});
        }
      }
    }
  }
  return runs;
}

const std::vector<int>& SweepConfig::NmctsOf(const std::string& rule) const {
  auto own = rule_n_mcts.find(rule);
  return own == rule_n_mcts.end() ? n_mcts : own->second;
}

std::string SweepConfig::SeedsText() const {
  if (seeds.empty()) return "";
  if (seeds == SeedRange(seeds.front(), seeds.back())) {
    return seeds.front() == 1 ? absl::StrCat(seeds.back())
                              : absl::StrCat(seeds.front(), "-", seeds.back());
  }
  return absl::StrJoin(seeds, ",");
}

std::vector<std::string> SweepConfig::GridArgs() const {
  std::vector<std::string> args = {
      absl::StrCat("--n_mcts=", absl::StrJoin(n_mcts, ",")),
      absl::StrCat("--seeds=", SeedsText())};
  // Only when it says more than the default: a binary without rules has no
  // --planning flag.
  if (planning != std::vector<std::string>{kFixedPlanning}) {
    args.push_back(absl::StrCat("--planning=", absl::StrJoin(planning, ",")));
  }
  for (const auto& [rule, list] : rule_n_mcts) {
    args.push_back(
        absl::StrCat("--rule_n_mcts=", rule, "=", absl::StrJoin(list, ",")));
  }
  for (const auto& [name, values] : grid) {
    args.push_back(
        absl::StrCat("--grid=", name, "=", absl::StrJoin(values, ",")));
  }
  return args;
}

std::vector<std::string> SweepConfig::SettingArgs() const {
  std::vector<std::string> args;
  for (const auto& [name, value] : settings) {
    args.push_back(absl::StrCat("--", name, "=", value));
  }
  return args;
}

Json SweepConfig::ToJson() const {
  Json json = {{"n_mcts", n_mcts}};
  // Seeds 1..N as N, as sweeps wrote before seeds could be chosen.
  if (!seeds.empty() && seeds == SeedRange(1, seeds.back())) {
    json["seeds"] = seeds.back();
  } else {
    json["seeds"] = seeds;
  }
  json["planning"] = planning;
  if (!rule_n_mcts.empty()) json["rule_n_mcts"] = rule_n_mcts;
  if (!grid.empty()) json["grid"] = grid;
  json["settings"] = settings;
  return json;
}

absl::StatusOr<SweepConfig> SweepConfig::FromJson(const Json& json) {
  SweepConfig spec;
  PONDER_ASSIGN_OR_RETURN(const Json* n_mcts, JsonFind(json, "n_mcts"));
  PONDER_ASSIGN_OR_RETURN(spec.n_mcts, PositiveInts(*n_mcts, "n_mcts"));
  PONDER_ASSIGN_OR_RETURN(const Json* seeds, JsonFind(json, "seeds"));
  if (seeds->is_array()) {
    PONDER_ASSIGN_OR_RETURN(spec.seeds, PositiveInts(*seeds, "seeds"));
    std::sort(spec.seeds.begin(), spec.seeds.end());
    spec.seeds.erase(std::unique(spec.seeds.begin(), spec.seeds.end()),
                     spec.seeds.end());
  } else {
    PONDER_ASSIGN_OR_RETURN(const int count, JsonAs<int>(*seeds, "seeds"));
    spec.seeds = SeedRange(1, count);
  }
  if (spec.seeds.empty()) {
    return absl::InvalidArgumentError("'seeds' must name at least one seed");
  }
  if (json.contains("planning")) {
    PONDER_ASSIGN_OR_RETURN(const Json* rules, JsonGetArray(json, "planning"));
    spec.planning.clear();
    for (const Json& rule : *rules) {
      PONDER_ASSIGN_OR_RETURN(std::string name,
                              JsonAs<std::string>(rule, "'planning'"));
      spec.planning.push_back(std::move(name));
    }
  }
  if (json.contains("rule_n_mcts")) {
    PONDER_ASSIGN_OR_RETURN(const Json* rules,
                            JsonGetObject(json, "rule_n_mcts"));
    for (const auto& [rule, list] : rules->items()) {
      PONDER_ASSIGN_OR_RETURN(spec.rule_n_mcts[rule],
                              PositiveInts(list, "rule_n_mcts." + rule));
    }
  }
  if (json.contains("grid")) {
    PONDER_ASSIGN_OR_RETURN(const Json* grid, JsonGetObject(json, "grid"));
    for (const auto& [name, values] : grid->items()) {
      const std::string key = "grid." + name;
      if (!values.is_array() || values.empty()) {
        return absl::InvalidArgumentError(
            absl::StrCat("'", key, "' must be a list of texts"));
      }
      for (const Json& value : values) {
        PONDER_ASSIGN_OR_RETURN(std::string text,
                                JsonAs<std::string>(value, "'" + key + "'"));
        spec.grid[name].push_back(std::move(text));
      }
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
