// The figure script plot/plot_sweep.py and the modules of run- and
// sweep-directory names it imports (plot/run_files.py, plot/sweep_files.py),
// and plot/plot_eval_paths.py, compiled into the binary so that `ponder plot`
// and `ponder eval` work from any copy of `ponder` (experiment/figures.h
// writes the first three next to the figures it makes and runs the script).
#ifndef PONDER_EXPERIMENT_PLOT_SCRIPT_H_
#define PONDER_EXPERIMENT_PLOT_SCRIPT_H_

namespace ponder {

extern const char kPlotSweepScript[];
extern const char kRunFilesModule[];
extern const char kSweepFilesModule[];
// plot/plot_eval_paths.py, which `ponder eval` runs with `python3 -c`.
extern const char kPlotEvalPathsScript[];

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_PLOT_SCRIPT_H_
