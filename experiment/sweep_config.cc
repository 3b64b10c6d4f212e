#include "experiment/sweep_config.h"

#include <algorithm>
#include <map>
#include <utility>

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

// The texts of `config` a sweep's runs share.
std::map<std::string, std::string> SharedSettings(
    const ExperimentConfig& config) {
  std::map<std::string, std::string> settings = ToSettingTexts(config);
  settings.erase("n_mcts");
  settings.erase("seed");
  settings.erase("planning");
  return settings;
}

}  // namespace

SweepConfig SweepConfigFor(const ExperimentConfig& base,
                           std::vector<int> n_mcts, int seeds,
                           std::vector<std::string> planning) {
  return {.n_mcts = std::move(n_mcts),
          .seeds = seeds,
          .planning = std::move(planning),
          .settings = SharedSettings(base)};
}

absl::StatusOr<std::vector<int>> ParseNmctsList(std::string_view text) {
  std::vector<int> values;
  for (absl::string_view item :
       absl::StrSplit(absl::string_view(text.data(), text.size()), ',')) {
    item = absl::StripAsciiWhitespace(item);
    int value = 0;
    if (!absl::SimpleAtoi(item, &value) || value < 1) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--n_mcts must be a comma-separated list of integers >= 1, got '",
          std::string(text), "'"));
    }
    values.push_back(value);
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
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
    return absl::StrCat("--planning=", absl::StrJoin(spec.planning, ","),
                        " --n_mcts=", absl::StrJoin(spec.n_mcts, ","),
                        " --seeds=", spec.seeds);
  };
  if (stored.planning == current.planning && stored.n_mcts == current.n_mcts &&
      stored.seeds == current.seeds) {
    return absl::OkStatus();
  }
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
  PONDER_ASSIGN_OR_RETURN(ExperimentConfig now,
                          ExperimentConfigFromTexts(current.settings));
  // Both have every setting.
  const std::map<std::string, std::string> now_settings = SharedSettings(now);
  for (const auto& [name, text] : SharedSettings(*before)) {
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
