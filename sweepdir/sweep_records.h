// What a sweep directory records of the sweep itself: its grid of runs
// (SweepRun, each run's name and folder) and its spec (SweepSpec, kept in
// sweep.json by sweep_spec_file.h).
//
//   SweepSpec spec = ...;  // experiment/sweep_spec.h: SweepSpecFor()
//   for (const SweepRun& run : spec.Runs()) {  // the grid order, below
//     PONDER_ASSIGN_OR_RETURN(ExperimentConfig config, run.ConfigFrom(base));
//     std::string dir = SweepDirectory(sweep_dir).Run(run.Name());
//   }
//
// The grid order, which `ponder sweep --only_index=I` indexes from 0: the
// rules as --planning lists them; within a rule n_mcts ascending, then seed
// ascending. The rule `paper` sets its own budget, so it has one run per
// seed instead of one per (n_mcts, seed); every other rule takes n_mcts as
// its target mean traces per step. E.g. --planning=fixed,paper,kl
// --n_mcts=4,8 --seeds=2: n4-s1 n4-s2 n8-s1 n8-s2 paper-s1 paper-s2
// kl-n4-s1 kl-n4-s2 kl-n8-s1 kl-n8-s2 (indexes 0..9).
#ifndef PONDER_SWEEPDIR_SWEEP_RECORDS_H_
#define PONDER_SWEEPDIR_SWEEP_RECORDS_H_

#include <map>
#include <string>
#include <vector>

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
  // Its folder's name under the sweep's runs/ (and of its log and lock):
  // "n8-s1" for a fixed run, "paper-s1", "kl-n8-s1" for the other rules.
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

}  // namespace ponder

#endif  // PONDER_SWEEPDIR_SWEEP_RECORDS_H_
