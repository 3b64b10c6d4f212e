#include "experiment/sweep_config.h"

#include <algorithm>
#include <map>
#include <utility>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "common/status_macros.h"
#include "experiment/paper_defaults.h"
#include "planning/planning_rules.h"
#include "settings/experiment_settings.h"
#include "sweepdir/sweep_directory.h"

namespace ponder {
namespace {

// The settings a sweep's runs set themselves rather than share.
constexpr const char* kRunSettings[] = {"n_mcts", "seed", "planning"};

// The texts of `config` a sweep's runs share: all but the run settings and
// the axes of `grid`.
SweepSettings SharedSettings(
    const ExperimentConfig& config,
    const std::map<std::string, std::vector<std::string>>& grid) {
  SweepSettings settings = ToSettingTexts(config);
  for (const char* name : kRunSettings) settings.erase(name);
  for (const auto& [name, values] : grid) settings.erase(name);
  return settings;
}

// "a,b" for the names of `grid`'s axes; "none" if it has none.
std::string AxisNames(
    const std::map<std::string, std::vector<std::string>>& grid) {
  std::vector<std::string> names;
  for (const auto& [name, values] : grid) names.push_back(name);
  return names.empty() ? "none" : absl::StrJoin(names, ",");
}

// "1,4,4,2" -> {1, 2, 4}; an error naming `flag` unless every item is an
// integer >= 1.
absl::StatusOr<std::vector<int>> ParsePositiveList(std::string_view flag,
                                                   absl::string_view text) {
  std::vector<int> values;
  for (absl::string_view item : absl::StrSplit(text, ',')) {
    item = absl::StripAsciiWhitespace(item);
    int value = 0;
    if (!absl::SimpleAtoi(item, &value) || value < 1) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--", std::string(flag),
          " must be a comma-separated list of integers >= 1, got '",
          std::string(text), "'"));
    }
    values.push_back(value);
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

// "NAME=REST" split at the first '=', or an error naming `flag` and `form`.
absl::StatusOr<std::pair<std::string, std::string>> SplitNamed(
    std::string_view flag, std::string_view form, const std::string& text) {
  const size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size()) {
    return absl::InvalidArgumentError(
        absl::StrCat("--", std::string(flag), " must be ", std::string(form),
                     ", got '", text, "'"));
  }
  return std::make_pair(text.substr(0, equals), text.substr(equals + 1));
}

}  // namespace

SweepConfig SweepConfigFor(const ExperimentConfig& base, SweepConfig grid) {
  grid.settings = SharedSettings(base, grid.grid);
  return grid;
}

absl::StatusOr<std::vector<int>> ParseNmctsList(std::string_view text) {
  return ParsePositiveList("n_mcts",
                           absl::string_view(text.data(), text.size()));
}

absl::StatusOr<std::vector<int>> ParseSeeds(std::string_view text) {
  const absl::string_view given =
      absl::StripAsciiWhitespace(absl::string_view(text.data(), text.size()));
  const auto invalid = [&] {
    return absl::InvalidArgumentError(
        absl::StrCat("--seeds must be a count N (seeds 1..N), a range A-B or a "
                     "comma-separated list of seeds, each >= 1, got '",
                     std::string(text), "'"));
  };
  if (absl::StrContains(given, ',')) {
    absl::StatusOr<std::vector<int>> seeds = ParsePositiveList("seeds", given);
    if (!seeds.ok()) return invalid();
    return seeds;
  }
  int first = 1;
  int last = 0;
  if (const size_t dash = given.find('-'); dash != absl::string_view::npos) {
    if (!absl::SimpleAtoi(given.substr(0, dash), &first) ||
        !absl::SimpleAtoi(given.substr(dash + 1), &last)) {
      return invalid();
    }
  } else if (!absl::SimpleAtoi(given, &last)) {
    return invalid();
  }
  if (first < 1 || last < first) return invalid();
  return SeedRange(first, last);
}

absl::StatusOr<std::map<std::string, std::vector<int>>> ParseRuleNmcts(
    const std::vector<std::string>& texts,
    const std::vector<std::string>& planning) {
  std::map<std::string, std::vector<int>> lists;
  for (const std::string& text : texts) {
    PONDER_ASSIGN_OR_RETURN(auto named,
                            SplitNamed("rule_n_mcts", "RULE=n1,n2,...", text));
    const auto& [rule, list] = named;
    if (std::find(planning.begin(), planning.end(), rule) == planning.end()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--rule_n_mcts=", text, ": ", rule,
          " is not one of --planning=", absl::StrJoin(planning, ",")));
    }
    const RuleRegistration* registration = FindPlanningRule(rule);
    if (registration != nullptr && !registration->uses_n_mcts) {
      return absl::InvalidArgumentError(
          absl::StrCat("--rule_n_mcts=", text, ": ", rule,
                       " sets its own traces and takes no n_mcts"));
    }
    if (lists.contains(rule)) {
      return absl::InvalidArgumentError(
          absl::StrCat("--rule_n_mcts names ", rule, " twice"));
    }
    PONDER_ASSIGN_OR_RETURN(lists[rule],
                            ParsePositiveList("rule_n_mcts", list));
  }
  return lists;
}

absl::StatusOr<std::map<std::string, std::vector<std::string>>> ParseGridAxes(
    const std::vector<std::string>& texts, const ExperimentConfig& base) {
  std::map<std::string, std::vector<std::string>> grid;
  for (const std::string& text : texts) {
    PONDER_ASSIGN_OR_RETURN(auto named,
                            SplitNamed("grid", "SETTING=v1,v2,...", text));
    const auto& [name, list] = named;
    const ExperimentSetting* setting = FindExperimentSetting(name);
    if (setting == nullptr ||
        std::find(std::begin(kRunSettings), std::end(kRunSettings), name) !=
            std::end(kRunSettings)) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--grid=", text, ": ", name,
          " is not a setting a grid can vary (any experiment flag of "
          "`ponder run --help` but n_mcts, seed and planning, which have "
          "--n_mcts, --seeds and --planning)"));
    }
    if (grid.contains(name)) {
      return absl::InvalidArgumentError(
          absl::StrCat("--grid names ", name, " twice"));
    }
    std::vector<std::string>& values = grid[name];
    for (absl::string_view item : absl::StrSplit(list, ',')) {
      ExperimentConfig config = base;
      if (absl::Status parsed = setting->parse(item, &config); !parsed.ok()) {
        return absl::InvalidArgumentError(
            absl::StrCat("--grid=", text, ": ", parsed.message()));
      }
      std::string value = setting->text(config);
      if (std::find(values.begin(), values.end(), value) == values.end()) {
        values.push_back(std::move(value));
      }
    }
  }
  return grid;
}

absl::StatusOr<std::vector<std::string>> ParsePlanningList(
    std::string_view text) {
  std::vector<std::string> rules;
  for (absl::string_view item :
       absl::StrSplit(absl::string_view(text.data(), text.size()), ',')) {
    item = absl::StripAsciiWhitespace(item);
    if (item.empty() || !std::all_of(item.begin(), item.end(), [](char c) {
          return (c >= 'a' && c <= 'z') || c == '_';
        })) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--planning must be a comma-separated list of rule names (",
          absl::StrJoin(PlanningRuleNames(), ", "), "), got '",
          std::string(text), "'"));
    }
    if (std::find(rules.begin(), rules.end(), item) == rules.end()) {
      rules.emplace_back(item);
    }
  }
  return rules;
}

absl::Status CheckSameGrid(const SweepConfig& stored,
                           const SweepConfig& current) {
  auto describe = [](const SweepConfig& spec) {
    std::vector<std::string> args = spec.GridArgs();
    // Named even when it is the default: the grids may differ in it alone.
    if (spec.planning == std::vector<std::string>{kFixedPlanning}) {
      args.insert(args.begin(), absl::StrCat("--planning=", kFixedPlanning));
    }
    return absl::StrJoin(args, " ");
  };
  if (stored.GridArgs() == current.GridArgs()) return absl::OkStatus();
  return absl::FailedPreconditionError(
      absl::StrCat("this sweep directory's grid is ", describe(stored),
                   " but this command's is ", describe(current),
                   "; an index names a run of one fixed grid: give the grid ",
                   kSweepConfigFile, " holds"));
}

absl::Status CheckSameSettings(const SweepConfig& stored,
                               const SweepConfig& current) {
  absl::StatusOr<ExperimentConfig> before =
      ExperimentConfigFromTexts(stored.settings);
  if (!before.ok()) {
    return absl::FailedPreconditionError(absl::StrCat(
        "this sweep directory's settings do not read as a configuration (",
        before.status().message(), "); use another --out"));
  }
  if (AxisNames(stored.grid) != AxisNames(current.grid)) {
    return absl::FailedPreconditionError(absl::StrCat(
        "this sweep directory's grid varies ", AxisNames(stored.grid),
        " but this command's varies ", AxisNames(current.grid),
        "; the runs of other axes are not mixed: give the same --grid "
        "settings (their values may differ) or another --out"));
  }
  PONDER_ASSIGN_OR_RETURN(ExperimentConfig now,
                          ExperimentConfigFromTexts(current.settings));
  // Both have every setting.
  const SweepSettings now_settings = SharedSettings(now, current.grid);
  for (const auto& [name, text] : SharedSettings(*before, stored.grid)) {
    const std::string& now_text = now_settings.at(name);
    if (text != now_text) {
      return absl::FailedPreconditionError(absl::StrCat(
          "this sweep directory was run with --", name, "=", text,
          " but this command has --", name, "=", now_text,
          "; runs under different settings are not mixed: use the same "
          "settings or another --out"));
    }
  }
  return absl::OkStatus();
}

}  // namespace ponder
