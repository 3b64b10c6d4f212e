#include "experiment/sweep_spec.h"

#include <algorithm>
#include <map>
#include <utility>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "common/experiment_settings.h"
#include "common/status_macros.h"
#include "experiment/paper_defaults.h"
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

SweepSpec SweepSpecFor(const ExperimentConfig& base, std::vector<int> n_mcts,
                       int seeds, std::vector<std::string> planning) {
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
          "--planning must be a comma-separated list of rule names (fixed, "
          "paper, kl, ...), got '",
          std::string(text), "'"));
    }
    if (std::find(rules.begin(), rules.end(), item) == rules.end()) {
      rules.emplace_back(item);
    }
  }
  return rules;
}

absl::Status CheckSameGrid(const SweepSpec& stored, const SweepSpec& current) {
  auto describe = [](const SweepSpec& spec) {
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
                   kSweepSpecFile, " holds"));
}

absl::Status CheckSameSettings(const SweepSpec& stored,
                               const SweepSpec& current) {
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

absl::StatusOr<SweepPreset> FindPreset(std::string_view name) {
  // The paper's full budgets on the modeled clock of the original's costs,
  // so a preset means what the paper's wall clock meant, on any machine.
  // Grids bracket the paper's best budgets (8, 32, 32), CartPole's finely;
  // RaceCar's is the grid of the original's recorded runs plus 8 below it.
  // The exploration schedule is left to the defaults, which are the paper's
  // per environment (paper_defaults.h).
  static const auto* presets = [] {
    // What every preset shares: the paper's sequential loop, charged on the
    // modeled clock of the original's costs.
    const std::map<std::string, std::string> paper = {
        {"schedule", "sync"},
        {"budget_kind", "modeled"},
        {"cost_profile", "paper2019"}};
    auto with = [&paper](std::map<std::string, std::string> settings) {
      settings.insert(paper.begin(), paper.end());
      return settings;
    };
    SweepPreset mountaincar = {
        "paper-mountaincar",
        150.0 * 60,
        {4, 8, 16, 32, 64, 128},
        5,
        with({{"env", "mountaincar"}, {"reward", "paper"}})};
    // The paper's MountainCar with the two changes that make it learn
    // (docs/reproduction.md): value targets from the returns the episodes
    // got instead of the search's bootstrapped values, which diverge with
    // gamma = 1, and actions greedy on the visit counts.
    SweepPreset learns = mountaincar;
    learns.name = "mountaincar-return-greedy";
    learns.settings.insert(
        {{"value_target", "return"}, {"argmax_actions", "true"}});
    return new std::vector<SweepPreset>{
        {"paper-cartpole",
         500.0,
         {1, 2, 4, 6, 8, 12, 16, 24, 32, 64, 128, 256},
         10,
         with({{"env", "cartpole"}})},
        mountaincar,
        learns,
        {"paper-racecar",
         270.0 * 60,
         {8, 16, 32, 64, 128},
         5,
         with({{"env", "racecar"}, {"episode", "paper"}})},
    };
  }();
  std::vector<std::string> known;
  for (const SweepPreset& preset : *presets) {
    if (preset.name == name) return preset;
    known.push_back(preset.name);
  }
  return absl::NotFoundError(
      absl::StrCat("--preset: unknown preset '", std::string(name),
                   "' (known: ", absl::StrJoin(known, ", "), ")"));
}

}  // namespace ponder
