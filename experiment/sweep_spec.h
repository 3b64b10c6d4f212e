// What a planning-budget sweep runs: a grid of n_mcts values times seeds
// 1..S, every run sharing the same other settings; and the paper's presets.
//
//   PONDER_ASSIGN_OR_RETURN(std::vector<int> grid, ParseNmctsList("1,4,16"));
//   SweepSpec spec = SweepSpecFor(base, grid, /*seeds=*/2);
//   for (const SweepRun& run : spec.Runs()) {  // n_mcts ascending, then seed
//     ExperimentConfig config = run.ConfigFrom(base);
//   }
//
// A sweep directory keeps its spec in sweep.json, the shared settings as
// flag texts. Rerunning a sweep compares the settings with
// CheckSameSettings(), so runs made under different settings are never
// mixed into one table; the grid and the number of seeds may grow between
// invocations (each run is its own (n_mcts, seed) pair).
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

struct SweepRun {
  int n_mcts = 0;
  int seed = 0;
  // Folder under the sweep's runs/, e.g. "n8-s1".
  std::string Name() const;
  // The run's configuration in a sweep over `base`: base with this run's
  // n_mcts and seed.
  ExperimentConfig ConfigFrom(const ExperimentConfig& base) const;
};

struct SweepSpec {
  std::vector<int> n_mcts;  // ascending, distinct, each >= 1
  int seeds = 3;            // runs use seeds 1..seeds
  // Flag name -> text shared by every run (everything but n_mcts and seed).
  std::map<std::string, std::string> settings;

  std::vector<SweepRun> Runs() const;
  // "--name=value" for every setting.
  std::vector<std::string> SettingArgs() const;

  Json ToJson() const;
  // Errors name the key of sweep.json at fault.
  static absl::StatusOr<SweepSpec> FromJson(const Json& json);
};

// The sweep over `base`: its settings are ToFlagArgs(base)'s but n_mcts and
// seed, which each run sets.
SweepSpec SweepSpecFor(const ExperimentConfig& base, std::vector<int> n_mcts,
                       int seeds);

// `sweep_dir`/sweep.json: NotFound if there is none (not a sweep yet),
// InvalidArgument naming the file if it does not parse.
absl::StatusOr<SweepSpec> ReadSweepSpec(const std::string& sweep_dir);
absl::Status WriteSweepSpec(const std::string& sweep_dir,
                            const SweepSpec& spec);

// "1,2,4,8" -> {1, 2, 4, 8}, sorted and without duplicates. An empty list,
// a non-integer or a value below 1 is InvalidArgument naming --n_mcts.
absl::StatusOr<std::vector<int>> ParseNmctsList(std::string_view text);

// OK if `stored` and `current` give runs the same settings; otherwise
// FailedPrecondition naming the first setting that differs and both values.
// Both are read as configurations first (experiment/paper_defaults.h), so a
// value written another way is the same setting: a budget of 500s or 8m20s,
// an empty --c_start or the paper's value for the environment, a setting an
// older sweep.json lacks or its default.
absl::Status CheckSameSettings(const SweepSpec& stored,
                               const SweepSpec& current);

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
