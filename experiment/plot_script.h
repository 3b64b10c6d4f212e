// The figure script plot/plot_sweep.py and the modules of run- and
// sweep-directory names it imports (plot/run_files.py, plot/sweep_files.py),
// compiled into the binary so that `ponder plot` works from any copy of
// `ponder` (experiment/figures.h writes all three next to the figures it
// makes and runs the script).
#ifndef PONDER_EXPERIMENT_PLOT_SCRIPT_H_
#define PONDER_EXPERIMENT_PLOT_SCRIPT_H_

namespace ponder {

extern const char kPlotSweepScript[];
extern const char kRunFilesModule[];
extern const char kSweepFilesModule[];

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_PLOT_SCRIPT_H_
