#include "experiment/sweep_spec.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <map>
#include <utility>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "common/experiment_settings.h"
#include "common/file_util.h"
#include "common/status_macros.h"
#include "experiment/paper_defaults.h"

namespace ponder {

std::string SweepRun::Name() const {
  if (planning == kPaperPlanning) return absl::StrCat("paper-s", seed);
  const std::string name = absl::StrCat("n", n_mcts, "-s", seed);
  return planning == kFixedPlanning ? name : absl::StrCat(planning, "-", name);
}

absl::StatusOr<ExperimentConfig> SweepRun::ConfigFrom(
    const ExperimentConfig& base) const {
  ExperimentConfig config = base;
  if (n_mcts > 0) config.n_mcts = n_mcts;
  config.seed = static_cast<uint64_t>(seed);
  // A fixed run sets no rule, so it is the run it was before rules existed.
  if (planning != kFixedPlanning) {
    if (absl::Status applied =
            ApplySettingTexts({{"planning", planning}}, &config);
        !applied.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("--planning=", planning, ": this binary cannot run it (",
                       applied.message(), ")"));
    }
  }
  return config;
}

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

std::vector<SweepRun> SweepSpec::Runs() const {
  std::vector<SweepRun> runs;
  for (const std::string& rule : planning) {
    if (rule == kPaperPlanning) {
      for (int seed = 1; seed <= seeds; ++seed) runs.push_back({0, seed, rule});
      continue;
    }
    for (int n : n_mcts) {
      for (int seed = 1; seed <= seeds; ++seed) runs.push_back({n, seed, rule});
    }
  }
  return runs;
}

std::vector<std::string> SweepSpec::SettingArgs() const {
  std::vector<std::string> args;
  for (const auto& [name, value] : settings) {
    args.push_back(absl::StrCat("--", name, "=", value));
  }
  return args;
}

Json SweepSpec::ToJson() const {
  return {{"n_mcts", n_mcts},
          {"seeds", seeds},
          {"planning", planning},
          {"settings", settings}};
}

absl::StatusOr<SweepSpec> SweepSpec::FromJson(const Json& json) {
  SweepSpec spec;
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

absl::StatusOr<SweepSpec> ReadSweepSpec(const std::string& sweep_dir) {
  const std::string path = sweep_dir + "/sweep.json";
  PONDER_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  absl::StatusOr<Json> json = ParseJson(text);
  absl::StatusOr<SweepSpec> spec =
      json.ok() ? SweepSpec::FromJson(*json) : json.status();
  if (!spec.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": ", spec.status().message()));
  }
  return spec;
}

absl::Status WriteSweepSpec(const std::string& sweep_dir,
                            const SweepSpec& spec) {
  return WriteFileAtomically(sweep_dir + "/sweep.json",
                             DumpJson(spec.ToJson()) + "\n");
}

absl::StatusOr<bool> WriteSweepSpecIfAbsent(const std::string& sweep_dir,
                                            const SweepSpec& spec) {
  const std::string path = sweep_dir + "/sweep.json";
  // Unique per process on any node: every pod's pid may be 1.
  char host[256] = {};
  gethostname(host, sizeof(host) - 1);
  const std::string draft = absl::StrCat(path, ".", host, ".", getpid());
  PONDER_RETURN_IF_ERROR(
      WriteFileAtomically(draft, DumpJson(spec.ToJson()) + "\n"));
  const int linked = link(draft.c_str(), path.c_str());
  const int error = errno;
  unlink(draft.c_str());
  if (linked == 0) return true;
  if (error == EEXIST) return false;
  return absl::InternalError(
      absl::StrCat("cannot create ", path, ": ", std::strerror(error)));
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
  return absl::FailedPreconditionError(absl::StrCat(
      "this sweep directory's grid is ", describe(stored),
      " but this command's is ", describe(current),
      "; an index names a run of one fixed grid: give the grid sweep.json "
      "holds"));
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
