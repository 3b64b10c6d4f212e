// The figure script plot/plot_sweep.py, compiled into the binary so that
// `ponder plot` works from any copy of `ponder` (experiment/figures.h writes
// it next to the figures it makes and runs it).
#ifndef PONDER_EXPERIMENT_PLOT_SCRIPT_H_
#define PONDER_EXPERIMENT_PLOT_SCRIPT_H_

namespace ponder {

extern const char kPlotSweepScript[];

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_PLOT_SCRIPT_H_
