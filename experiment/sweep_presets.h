// The paper's experiments as sweeps, for `ponder sweep --preset=NAME`: each
// one's budget (the paper's, on the modeled clock of the original's costs),
// its environment's settings and an n_mcts grid around the paper's best.
//
//   PONDER_ASSIGN_OR_RETURN(SweepPreset preset, FindPreset("paper-cartpole"));
//   // preset.budget_seconds == 500, preset.settings["env"] == "cartpole"
//
// The exploration schedule is left to the defaults, which are the paper's
// per environment (experiment/paper_defaults.h).
#ifndef PONDER_EXPERIMENT_SWEEP_PRESETS_H_
#define PONDER_EXPERIMENT_SWEEP_PRESETS_H_

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace ponder {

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

#endif  // PONDER_EXPERIMENT_SWEEP_PRESETS_H_
