// Makes a sweep's figures (`ponder plot DIR` and the end of `ponder sweep`)
// and the figure of the paths `ponder eval` drove.
//
//   PONDER_ASSIGN_OR_RETURN(std::vector<std::string> files,
//                           MakeFigures("sweeps/cartpole", FigureOptions()));
//
// Needs the sweep directory's spec and sweep.csv (written by the sweep;
// sweepdir/sweep_directory.h names every file here). For RaceCar it first
// evaluates the policy network of kept checkpoints on a grid of ball
// positions (policy_entropy.h) and writes the grids to the figures' data
// folder. Then it writes plot/plot_sweep.py, with the modules it imports,
// into the figures folder and runs it with matplotlib, logging to the
// sweep's plot log. FailedPrecondition if matplotlib is missing.
#ifndef PONDER_EXPERIMENT_FIGURES_H_
#define PONDER_EXPERIMENT_FIGURES_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "experiment/policy_entropy.h"

namespace ponder {

// Debian's Python, which has matplotlib.
inline constexpr char kFigurePython[] = "/usr/bin/python3";

struct FigureOptions {
  std::string python = kFigurePython;
  // RaceCar: the n_mcts values whose policy entropy is drawn; empty: all.
  std::vector<int> entropy_n_mcts;
  int entropy_checkpoints = 4;  // checkpoints per run, spread over the budget
  EntropyGridOptions grid;
};

// The figure files written (PNG and SVG), sorted.
absl::StatusOr<std::vector<std::string>> MakeFigures(
    const std::string& sweep_dir, const FigureOptions& options);

// RaceCar's paths in `ponder eval` (agent/run_evaluation.h):
// plot/plot_eval_paths.py on its eval.csv and eval_steps.csv, written as
// `figure`.png and .svg, the script's output to `log`. Returns the two
// files; FailedPrecondition if matplotlib is missing.
absl::StatusOr<std::vector<std::string>> MakeEvalPathsFigure(
    const std::string& eval_csv, const std::string& steps_csv,
    const std::string& figure, const std::string& log,
    const std::string& python = kFigurePython);

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_FIGURES_H_
