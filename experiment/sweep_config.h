// What a sweep runs: a grid of planning rules times n_mcts values times
// seeds 1..S, every run sharing the same other settings. A sweep directory
// keeps its SweepConfig in sweep.json.
//
//   PONDER_ASSIGN_OR_RETURN(std::vector<int> n_mcts, ParseNmctsList("1,4,16"));
//   PONDER_ASSIGN_OR_RETURN(std::vector<std::string> rules,
//                           ParsePlanningList("fixed,kl"));
//   SweepConfig sweep = SweepConfigFor(base, n_mcts, /*seeds=*/2, rules);
//   for (const SweepRun& run : sweep.Runs()) {  // in the grid order
//     PONDER_ASSIGN_OR_RETURN(ExperimentConfig config, run.ConfigFrom(base));
//   }
//
// The grid order, which `ponder sweep --only_index=I` indexes from 0: the
// rules as --planning lists them; within a rule n_mcts ascending, then seed
// ascending. A rule that sets its own traces (RuleRegistration::uses_n_mcts
// false, e.g. paper) has one run per seed instead of one per (n_mcts, seed).
// Runs are named "n8-s1" for fixed (so an n_mcts sweep extends to a rule
// comparison reusing its runs), "kl-n8-s1" for another rule and "paper-s1"
// for one that sets its own traces. E.g. --planning=fixed,paper,kl
// --n_mcts=4,8 --seeds=2: n4-s1 n4-s2 n8-s1 n8-s2 paper-s1 paper-s2
// kl-n4-s1 kl-n4-s2 kl-n8-s1 kl-n8-s2 (indexes 0..9).
//
// Rerunning a sweep compares its settings with CheckSameSettings(), so runs
// made under different settings are never mixed into one table; the rules,
// the grid and the number of seeds may grow between invocations.
#ifndef PONDER_EXPERIMENT_SWEEP_CONFIG_H_
#define PONDER_EXPERIMENT_SWEEP_CONFIG_H_

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/json.h"
#include "settings/experiment_config.h"

namespace ponder {

// The rule of a sweep that names none: the paper's fixed n_mcts.
inline constexpr char kFixedPlanning[] = "fixed";

struct SweepRun {
  int n_mcts = 0;  // 0 for a rule that sets its own traces
  int seed = 0;
  std::string planning = kFixedPlanning;
  // Its folder under the sweep's runs/ (above).
  std::string Name() const;
  // The run's configuration in a sweep over `base`: base with this run's
  // n_mcts, seed and --planning; an error naming the rule if this binary
  // has none by that name (a sweep.json another build wrote).
  absl::StatusOr<ExperimentConfig> ConfigFrom(
      const ExperimentConfig& base) const;
};

struct SweepConfig {
  std::vector<int> n_mcts;  // ascending, distinct, each >= 1
  int seeds = 3;            // runs use seeds 1..seeds
  // Rules in --planning's order, distinct; a sweep.json without the key
  // (which sweeps of n_mcts alone write) means fixed only.
  std::vector<std::string> planning = {kFixedPlanning};
  // Flag name -> text shared by every run (everything but n_mcts, seed and
  // planning).
  std::map<std::string, std::string> settings;

  // In the grid order (above).
  std::vector<SweepRun> Runs() const;
  // "--name=value" for every setting.
  std::vector<std::string> SettingArgs() const;

  Json ToJson() const;
  // Errors name the key of sweep.json at fault.
  static absl::StatusOr<SweepConfig> FromJson(const Json& json);
};

// The sweep over `base`: its settings are ToFlagArgs(base)'s but n_mcts,
// seed and planning, which each run sets.
SweepConfig SweepConfigFor(const ExperimentConfig& base,
                           std::vector<int> n_mcts, int seeds,
                           std::vector<std::string> planning = {
                               kFixedPlanning});

// `sweep_dir`/sweep.json: NotFound if there is none (not a sweep yet),
// InvalidArgument naming the file if it does not parse.
absl::StatusOr<SweepConfig> ReadSweepConfig(const std::string& sweep_dir);
absl::Status WriteSweepConfig(const std::string& sweep_dir,
                              const SweepConfig& spec);
// Writes sweep.json only if there is none, atomically even against other
// processes doing the same on a shared volume (a hard link, which fails if
// the name exists): true if this call wrote it.
absl::StatusOr<bool> WriteSweepConfigIfAbsent(const std::string& sweep_dir,
                                              const SweepConfig& spec);

// "1,2,4,8" -> {1, 2, 4, 8}, sorted and without duplicates. An empty list,
// a non-integer or a value below 1 is InvalidArgument naming --n_mcts.
absl::StatusOr<std::vector<int>> ParseNmctsList(std::string_view text);

// "fixed,kl" -> {"fixed", "kl"}, in the given order without duplicates. An
// empty entry or one that is not a lower-case name ([a-z_]+, it names run
// folders) is InvalidArgument naming --planning and the registered rules
// (planning/planning_rules.h); whether this binary has the rule is
// SweepRun::ConfigFrom's to say, as for the rules a sweep.json names.
absl::StatusOr<std::vector<std::string>> ParsePlanningList(
    std::string_view text);

// OK if `stored` and `current` give runs the same settings; otherwise
// FailedPrecondition naming the first setting that differs and both values.
// Both are read as configurations first (experiment/paper_defaults.h), so a
// value written another way is the same setting: a budget of 500s or 8m20s,
// an empty --c_start or the paper's value for the environment, a setting an
// older sweep.json lacks or its default.
absl::Status CheckSameSettings(const SweepConfig& stored,
                               const SweepConfig& current);

// OK if `stored` and `current` have the same grid (rules, n_mcts, seeds), so
// that an index means the same run in both; otherwise FailedPrecondition
// naming what differs. Runs of one grid made by separate processes
// (--only_index) need it; a whole sweep may grow its grid instead.
absl::Status CheckSameGrid(const SweepConfig& stored,
                           const SweepConfig& current);

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_SWEEP_CONFIG_H_
