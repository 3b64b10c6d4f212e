// What a sweep directory records of the sweep itself: its grid of runs
// (SweepRun, each run's name and folder) and its configuration (SweepConfig,
// kept in sweep.json by sweep_config_file.h).
//
//   SweepConfig spec = ...;  // experiment/sweep_config.h: SweepConfigFor()
//   for (const SweepRun& run : spec.Runs()) {  // the grid order, below
//     PONDER_ASSIGN_OR_RETURN(ExperimentConfig config, run.ConfigFrom(base));
//     std::string dir = SweepDirectory(sweep_dir).Run(run.Name());
//   }
//
// The grid order, which `ponder sweep --only_index=I` indexes from 0: the
// combinations of the extra axes (--grid), the first axis by name slowest and
// each axis's values as given; within a combination the rules as --planning
// lists them; within a rule its n_mcts ascending (the rule's own list if it
// has one, else the sweep's), then seed ascending. A rule that sets its own
// traces (RuleRegistration::uses_n_mcts false, e.g. paper) has one run per
// seed instead of one per (n_mcts, seed); every other rule takes n_mcts as
// its target mean traces per step. Runs are named "n8-s1" for fixed (so an
// n_mcts sweep extends to a rule comparison reusing its runs), "kl-n8-s1"
// for another rule and "paper-s1" for one that sets its own traces, each
// after "<setting>=<value>_" per extra axis ("learning_rate=0.01_n8-s1").
// E.g. --planning=fixed,paper,kl --n_mcts=4,8 --seeds=2: n4-s1 n4-s2 n8-s1
// n8-s2 paper-s1 paper-s2 kl-n4-s1 kl-n4-s2 kl-n8-s1 kl-n8-s2 (indexes
// 0..9).
#ifndef PONDER_SWEEPDIR_SWEEP_RECORDS_H_
#define PONDER_SWEEPDIR_SWEEP_RECORDS_H_

#include <map>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/json.h"
#include "settings/experiment_config.h"

namespace ponder {

// The rule of a sweep that names none: the paper's fixed n_mcts.
inline constexpr char kFixedPlanning[] = "fixed";

// Seeds first..last.
std::vector<int> SeedRange(int first, int last);

// Setting name -> text: a value of each extra axis, or every shared setting.
using SweepSettings = std::map<std::string, std::string>;

struct SweepRun {
  int n_mcts = 0;  // 0 for a rule that sets its own traces
  int seed = 0;
  std::string planning = kFixedPlanning;
  // Its value of each extra axis; empty in a sweep without --grid.
  SweepSettings axes = {};
  // Its folder's name under the sweep's runs/ (and of its log and lock):
  // see the names above.
  std::string Name() const;
  // The run's configuration in a sweep over `base`: base with this run's
  // axes, n_mcts, seed and --planning; an error naming the rule if this
  // binary has none by that name (a sweep.json another build wrote), or the
  // setting of an axis it cannot set.
  absl::StatusOr<ExperimentConfig> ConfigFrom(
      const ExperimentConfig& base) const;
};

struct SweepConfig {
  std::vector<int> n_mcts = {};  // ascending, distinct, each >= 1
  // The seeds of every (rule, n_mcts): ascending, distinct, each >= 1.
  std::vector<int> seeds = {1, 2, 3};
  // Rules in --planning's order, distinct; a sweep.json without the key
  // (which sweeps of n_mcts alone write) means fixed only.
  std::vector<std::string> planning = {kFixedPlanning};
  // Rule -> its own n_mcts list (ascending, distinct), instead of n_mcts.
  std::map<std::string, std::vector<int>> rule_n_mcts = {};
  // The extra axes (--grid): setting name -> its values' texts, distinct,
  // in the given order; crossed with the rest.
  std::map<std::string, std::vector<std::string>> grid = {};
  // Flag name -> text shared by every run (everything but n_mcts, seed,
  // planning and the extra axes).
  SweepSettings settings = {};

  // In the grid order (above).
  std::vector<SweepRun> Runs() const;
  // The n_mcts list of `rule`: its own or the sweep's.
  const std::vector<int>& NmctsOf(const std::string& rule) const;
  // The seeds as --seeds takes them: "3" for 1..3, "4-6", "1,3,5".
  std::string SeedsText() const;
  // The flags that give this grid to `ponder sweep`: --n_mcts, --seeds, and
  // where they say more than the defaults --planning, --rule_n_mcts and
  // --grid.
  std::vector<std::string> GridArgs() const;
  // "--name=value" for every setting.
  std::vector<std::string> SettingArgs() const;

  Json ToJson() const;
  // Errors name the key of sweep.json at fault.
  static absl::StatusOr<SweepConfig> FromJson(const Json& json);
};

}  // namespace ponder

#endif  // PONDER_SWEEPDIR_SWEEP_RECORDS_H_
