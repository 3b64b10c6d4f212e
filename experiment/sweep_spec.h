// What a planning-budget sweep runs: a grid of planning rules times n_mcts
// values times seeds 1..S, every run sharing the same other settings; and
// the paper's presets.
//
//   PONDER_ASSIGN_OR_RETURN(std::vector<int> grid, ParseNmctsList("1,4,16"));
//   PONDER_ASSIGN_OR_RETURN(std::vector<std::string> rules,
//                           ParsePlanningList("fixed,kl"));
//   SweepSpec spec = SweepSpecFor(base, grid, /*seeds=*/2, rules);
//   for (const SweepRun& run : spec.Runs()) {  // the grid order, below
//     PONDER_ASSIGN_OR_RETURN(ExperimentConfig config, run.ConfigFrom(base));
//   }
//
// The grid order, which `ponder sweep --only_index=I` indexes from 0: the
// rules as --planning lists them; within a rule n_mcts ascending, then seed
// ascending. The rule `paper` sets its own budget, so it has one run per
// seed instead of one per (n_mcts, seed); every other rule takes n_mcts as
// its target mean traces per step. E.g. --planning=fixed,paper,kl
// --n_mcts=4,8 --seeds=2: n4-s1 n4-s2 n8-s1 n8-s2 paper-s1 paper-s2
// kl-n4-s1 kl-n4-s2 kl-n8-s1 kl-n8-s2 (indexes 0..9).
//
// A sweep directory keeps its spec in sweep.json, the shared settings as
// flag texts. Rerunning a sweep compares the settings with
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
#include "common/json.h"

namespace ponder {

// The planning rule of today's fixed n_mcts, and the original's rule, which
// sets its own budget (the values of the run setting --planning).
inline constexpr char kFixedPlanning[] = "fixed";
inline constexpr char kPaperPlanning[] = "paper";

struct SweepRun {
  int n_mcts = 0;  // 0 for the rule `paper`, which ignores it
  int seed = 0;
  std::string planning = kFixedPlanning;
  // Folder under the sweep's runs/: "n8-s1" for a fixed run, "paper-s1",
  // "kl-n8-s1" for the other rules.
  std::string Name() const;
  // The run's configuration in a sweep over `base`: base with this run's
  // n_mcts, seed and, unless fixed, its --planning (an error naming the
  // rule if the binary has no such rule).
  absl::StatusOr<ExperimentConfig> ConfigFrom(
      const ExperimentConfig& base) const;
};

struct SweepSpec {
  std::vector<int> n_mcts;  // ascending, distinct, each >= 1
  int seeds = 3;            // runs use seeds 1..seeds
  // Rules in --planning's order, distinct; sweep.json without the key
  // (written before rules existed) means fixed only.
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
  static absl::StatusOr<SweepSpec> FromJson(const Json& json);
};

// The sweep over `base`: its settings are ToFlagArgs(base)'s but n_mcts,
// seed and planning, which each run sets.
SweepSpec SweepSpecFor(const ExperimentConfig& base, std::vector<int> n_mcts,
                       int seeds,
                       std::vector<std::string> planning = {kFixedPlanning});

// `sweep_dir`/sweep.json: NotFound if there is none (not a sweep yet),
// InvalidArgument naming the file if it does not parse.
absl::StatusOr<SweepSpec> ReadSweepSpec(const std::string& sweep_dir);
absl::Status WriteSweepSpec(const std::string& sweep_dir,
                            const SweepSpec& spec);
// Writes sweep.json only if there is none, atomically even against other
// processes doing the same on a shared volume (a hard link, which fails if
// the name exists): true if this call wrote it.
absl::StatusOr<bool> WriteSweepSpecIfAbsent(const std::string& sweep_dir,
                                            const SweepSpec& spec);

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
