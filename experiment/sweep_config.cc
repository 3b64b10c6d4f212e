#include "experiment/sweep_config.h"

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
#include "common/file_util.h"
#include "common/status_macros.h"
#include "experiment/paper_defaults.h"
#include "planning/planning_rules.h"
#include "settings/experiment_settings.h"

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

absl::StatusOr<SweepConfig> ReadSweepConfig(const std::string& sweep_dir) {
  const std::string path = sweep_dir + "/sweep.json";
  PONDER_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  absl::StatusOr<Json> json = ParseJson(text);
  absl::StatusOr<SweepConfig> spec =
      json.ok() ? SweepConfig::FromJson(*json) : json.status();
  if (!spec.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": ", spec.status().message()));
  }
  return spec;
}

absl::Status WriteSweepConfig(const std::string& sweep_dir,
                              const SweepConfig& spec) {
  return WriteFileAtomically(sweep_dir + "/sweep.json",
                             DumpJson(spec.ToJson()) + "\n");
}

absl::StatusOr<bool> WriteSweepConfigIfAbsent(const std::string& sweep_dir,
                                              const SweepConfig& spec) {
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
  return absl::FailedPreconditionError(absl::StrCat(
      "this sweep directory's grid is ", describe(stored),
      " but this command's is ", describe(current),
      "; an index names a run of one fixed grid: give the grid sweep.json "
      "holds"));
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
