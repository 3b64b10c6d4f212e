// What a sweep runs: a grid of planning rules times n_mcts values times
// seeds 1..S, every run sharing the same other settings, read from flags
// (the grid and its order: sweepdir/sweep_records.h; a sweep directory keeps
// its SweepConfig in sweep.json, sweepdir/sweep_config_file.h).
//
//   PONDER_ASSIGN_OR_RETURN(std::vector<int> n_mcts, ParseNmctsList("1,4,16"));
//   PONDER_ASSIGN_OR_RETURN(std::vector<std::string> rules,
//                           ParsePlanningList("fixed,kl"));
//   SweepConfig sweep = SweepConfigFor(base, n_mcts, /*seeds=*/2, rules);
//   for (const SweepRun& run : sweep.Runs()) {  // in the grid order
//     PONDER_ASSIGN_OR_RETURN(ExperimentConfig config, run.ConfigFrom(base));
//   }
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
#include "settings/experiment_config.h"
#include "sweepdir/sweep_records.h"

namespace ponder {

// The sweep over `base`: its settings are ToFlagArgs(base)'s but n_mcts,
// seed and planning, which each run sets.
SweepConfig SweepConfigFor(const ExperimentConfig& base,
                           std::vector<int> n_mcts, int seeds,
                           std::vector<std::string> planning = {
                               kFixedPlanning});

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
