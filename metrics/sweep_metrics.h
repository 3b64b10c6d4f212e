// The metrics of `ponder sweep --metrics_bind`: read from the sweep
// directory at each scrape, through its owners (sweepdir/, rundir/).
//
//   MetricsServer::Start(bind, [dir] { return SweepMetricsText(dir); });
//
// ponder_sweep_runs (label state: finished, live, dead, not started) counts
// the grid's runs; each run that has begun adds its metrics
// (metrics/run_metrics.h) with labels run (its name, "n8-s1") and env: a
// live one those of its progress.json, a finished one also its summary's
// counts and budget.json's seconds.
#ifndef PONDER_METRICS_SWEEP_METRICS_H_
#define PONDER_METRICS_SWEEP_METRICS_H_

#include <string>

namespace ponder {

// A sweep.json that cannot be read leaves only ponder_sweep_up 0.
std::string SweepMetricsText(const std::string& sweep_dir);

}  // namespace ponder

#endif  // PONDER_METRICS_SWEEP_METRICS_H_
