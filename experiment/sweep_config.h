// What a sweep runs: a grid of extra axes (any settings, --grid) times
// planning rules times n_mcts values (one list, or a rule's own) times seeds,
// every run sharing the same other settings, read from flags (the grid and
// its order: sweepdir/sweep_records.h; a sweep directory keeps its
// SweepConfig in sweep.json, sweepdir/sweep_config_file.h).
//
//   SweepConfig grid;
//   PONDER_ASSIGN_OR_RETURN(grid.n_mcts, ParseNmctsList("1,4,16"));
//   PONDER_ASSIGN_OR_RETURN(grid.seeds, ParseSeeds("1-5"));
//   PONDER_ASSIGN_OR_RETURN(grid.planning, ParsePlanningList("fixed,kl"));
//   PONDER_ASSIGN_OR_RETURN(grid.grid,
//                           ParseGridAxes({"learning_rate=0.01,0.001"}, base));
//   SweepConfig sweep = SweepConfigFor(base, std::move(grid));
//   for (const SweepRun& run : sweep.Runs()) {  // in the grid order
//     PONDER_ASSIGN_OR_RETURN(ExperimentConfig config, run.ConfigFrom(base));
//   }
//
// Rerunning a sweep compares its settings with CheckSameSettings(), so runs
// made under different settings are never mixed into one table; the rules,
// the n_mcts lists, the seeds and the axes' values may change between
// invocations (finished runs are reused by name: extending --seeds=3 to
// --seeds=6 runs seeds 4-6 only), the settings the axes vary may not.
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

// The sweep of `grid`'s axes, rules, n_mcts lists and seeds over `base`:
// its settings are ToFlagArgs(base)'s but n_mcts, seed, planning and the
// axes' settings, which each run sets.
SweepConfig SweepConfigFor(const ExperimentConfig& base, SweepConfig grid);

// "1,2,4,8" -> {1, 2, 4, 8}, sorted and without duplicates. An empty list,
// a non-integer or a value below 1 is InvalidArgument naming --n_mcts.
absl::StatusOr<std::vector<int>> ParseNmctsList(std::string_view text);

// --seeds: "N" -> 1..N, "A-B" -> A..B, "3,1,7" -> {1, 3, 7} (one seed S
// alone is "S-S"). Anything else, or a seed below 1, is InvalidArgument
// naming --seeds.
absl::StatusOr<std::vector<int>> ParseSeeds(std::string_view text);

// --rule_n_mcts, each "RULE=n1,n2": the rule's own n_mcts list. The rule
// must be one of `planning` and take n_mcts (not paper), and be named once;
// otherwise InvalidArgument naming --rule_n_mcts.
absl::StatusOr<std::map<std::string, std::vector<int>>> ParseRuleNmcts(
    const std::vector<std::string>& texts,
    const std::vector<std::string>& planning);

// --grid, each "SETTING=v1,v2": an axis of the sweep over any setting of
// the table (settings/experiment_settings.h) but n_mcts, seed and planning,
// which have their own. Each value is parsed as that setting over `base`
// and kept as its text there (so 500s and 8m20s are one value), without
// duplicates, in the given order. An unknown setting, one named twice, an
// empty list or a value that does not parse is InvalidArgument naming
// --grid and the setting. Whether every combination is a valid
// configuration is the caller's to check.
absl::StatusOr<std::map<std::string, std::vector<std::string>>> ParseGridAxes(
    const std::vector<std::string>& texts, const ExperimentConfig& base);

// "fixed,kl" -> {"fixed", "kl"}, in the given order without duplicates. An
// empty entry or one that is not a lower-case name ([a-z_]+, it names run
// folders) is InvalidArgument naming --planning and the registered rules
// (planning/planning_rules.h); whether this binary has the rule is
// SweepRun::ConfigFrom's to say, as for the rules a sweep.json names.
absl::StatusOr<std::vector<std::string>> ParsePlanningList(
    std::string_view text);

// OK if `stored` and `current` give runs the same settings and vary the same
// settings as axes (their values may differ); otherwise FailedPrecondition
// naming the first setting that differs and both values.
// Both are read as configurations first (experiment/paper_defaults.h), so a
// value written another way is the same setting: a budget of 500s or 8m20s,
// an empty --c_start or the paper's value for the environment, a setting an
// older sweep.json lacks or its default.
absl::Status CheckSameSettings(const SweepConfig& stored,
                               const SweepConfig& current);

// OK if `stored` and `current` have the same grid (axes, rules, n_mcts
// lists, seeds), so that an index means the same run in both; otherwise
// FailedPrecondition naming what differs. Runs of one grid made by separate
// processes
// (--only_index) need it; a whole sweep may grow its grid instead.
absl::Status CheckSameGrid(const SweepConfig& stored,
                           const SweepConfig& current);

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_SWEEP_CONFIG_H_
