// What a planning-budget sweep runs: the grid of planning rules times n_mcts
// values times seeds 1..S (sweepdir/sweep_records.h: SweepSpec, in the grid
// order described there) over the same other settings, read from flags; the
// checks that a sweep directory's spec and a command's agree; and the
// paper's presets.
//
//   PONDER_ASSIGN_OR_RETURN(std::vector<int> grid, ParseNmctsList("1,4,16"));
//   PONDER_ASSIGN_OR_RETURN(std::vector<std::string> rules,
//                           ParsePlanningList("fixed,kl"));
//   SweepSpec spec = SweepSpecFor(base, grid, /*seeds=*/2, rules);
//   for (const SweepRun& run : spec.Runs()) {  // in the grid order
//     PONDER_ASSIGN_OR_RETURN(ExperimentConfig config, run.ConfigFrom(base));
//   }
//
// A sweep directory keeps its spec (sweepdir/sweep_spec_file.h), the shared
// settings as flag texts. Rerunning a sweep compares the settings with
// CheckSameSettings(), so runs made under different settings are never
// mixed into one table; the rules, the grid and the number of seeds may grow
// between invocations (each run is its own (rule, n_mcts, seed) triple, and
// a fixed run's folder is named as before rules existed, so an n_mcts sweep
// extends to a rule comparison reusing its runs).
#ifndef PONDER_EXPERIMENT_SWEEP_SPEC_H_
#define PONDER_EXPERIMENT_SWEEP_SPEC_H_

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/experiment_config.h"
#include "sweepdir/sweep_records.h"

namespace ponder {

// The sweep over `base`: its settings are ToFlagArgs(base)'s but n_mcts,
// seed and planning, which each run sets.
SweepSpec SweepSpecFor(const ExperimentConfig& base, std::vector<int> n_mcts,
                       int seeds,
                       std::vector<std::string> planning = {kFixedPlanning});

// "1,2,4,8" -> {1, 2, 4, 8}, sorted and without duplicates. An empty list,
// a non-integer or a value below 1 is InvalidArgument naming --n_mcts.
absl::StatusOr<std::vector<int>> ParseNmctsList(std::string_view text);

// "fixed,kl" -> {"fixed", "kl"}, in the given order without duplicates. An
// empty entry or one that is not a lower-case name ([a-z_]+, it names run
// folders) is InvalidArgument naming --planning; whether the binary knows
// the rule is SweepRun::ConfigFrom's to say.
absl::StatusOr<std::vector<std::string>> ParsePlanningList(
    std::string_view text);

// OK if `stored` and `current` give runs the same settings; otherwise
// FailedPrecondition naming the first setting that differs and both values.
// Both are read as configurations first (experiment/paper_defaults.h), so a
// value written another way is the same setting: a budget of 500s or 8m20s,
// an empty --c_start or the paper's value for the environment, a setting an
// older sweep.json lacks or its default.
absl::Status CheckSameSettings(const SweepSpec& stored,
                               const SweepSpec& current);

// OK if `stored` and `current` have the same grid (rules, n_mcts, seeds), so
// that an index means the same run in both; otherwise FailedPrecondition
// naming what differs. Runs of one grid made by separate processes
// (--only_index) need it; a whole sweep may grow its grid instead.
absl::Status CheckSameGrid(const SweepSpec& stored, const SweepSpec& current);

// One of the paper's experiments (algorithm.md): its budget (modeled, at the
// original's costs), its environment's settings and an n_mcts grid around
// the paper's best.
struct SweepPreset {
  std::string name;         // e.g. "paper-cartpole"
  double budget_seconds;    // the paper's budget, in seconds
  std::vector<int> n_mcts;  // the grid
  int seeds;                // runs per n_mcts
  // Flag name -> value (environment and schedule).
  std::map<std::string, std::string> settings;
};

// The preset called `name`; NotFound listing the known presets otherwise.
absl::StatusOr<SweepPreset> FindPreset(std::string_view name);

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_SWEEP_SPEC_H_
