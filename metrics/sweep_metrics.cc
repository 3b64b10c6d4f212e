#include "metrics/sweep_metrics.h"

#include <map>
#include <optional>

#include "metrics/metric_families.h"
#include "metrics/run_metrics.h"
#include "rundir/run_reader.h"
#include "sweepdir/sweep_config_file.h"
#include "sweepdir/sweep_directory.h"

namespace ponder {

std::string SweepMetricsText(const std::string& sweep_dir) {
  MetricFamilies metrics;
  const MetricFamily up = {"ponder_sweep_up", "gauge",
                           "1 if the sweep's sweep.json could be read."};
  absl::StatusOr<SweepConfig> spec = ReadSweepConfig(sweep_dir);
  metrics.Add(up, {}, spec.ok() ? 1.0 : 0.0);
  if (!spec.ok()) return metrics.Text();
  const auto env = spec->settings.find("env");
  const std::string env_name = env == spec->settings.end() ? "" : env->second;
  std::map<Liveness, int> by_state;
  MetricFamilies runs;
  const SweepDirectory sweep(sweep_dir);
  for (const SweepRun& run : spec->Runs()) {
    const std::string dir = sweep.Run(run.Name());
    const RunLiveness liveness = RunLivenessNow(dir);
    ++by_state[liveness.liveness];
    if (!liveness.progress.has_value() &&
        liveness.liveness != Liveness::kFinished) {
      continue;
    }
    std::optional<RunProgress> progress = liveness.progress;
    if (!progress.has_value()) {
      absl::StatusOr<RunProgress> read = ReadRunProgress(dir);
      if (read.ok()) progress = *read;
    }
    std::optional<RunSummary> summary;
    std::optional<BudgetReport> budget;
    if (liveness.liveness == Liveness::kFinished) {
      absl::StatusOr<RunSummary> read_summary = ReadRunSummary(dir);
      if (read_summary.ok()) summary = *read_summary;
      absl::StatusOr<BudgetReport> read_budget = ReadBudgetReport(dir);
      if (read_budget.ok()) budget = *read_budget;
    }
    AddRunMetrics({.progress = progress ? &*progress : nullptr,
                   .summary = summary ? &*summary : nullptr,
                   .budget = budget ? &*budget : nullptr},
                  {{"run", run.Name()}, {"env", env_name}}, &runs);
  }
  for (const Liveness state : {Liveness::kFinished, Liveness::kLive,
                               Liveness::kDead, Liveness::kNotStarted}) {
    metrics.Add({"ponder_sweep_runs", "gauge",
                 "The sweep's runs by state (not started: missing)."},
                {{"state", LivenessName(state)}},
                static_cast<double>(by_state[state]));
  }
  return metrics.Text() + runs.Text();
}

}  // namespace ponder
