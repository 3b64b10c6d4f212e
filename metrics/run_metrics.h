// One run's metrics, from the records a run directory keeps
// (rundir/records.h): the learner's live ones for --metrics_bind, or what a
// sweep reads back from each of its runs' files.
//
//   RunMetricsInputs run{.progress = &progress, .summary = &counts,
//                        .budget = &budget};
//   MetricFamilies metrics;
//   AddRunMetrics(run, {{"env", "cartpole"}}, &metrics);
//
// Families (all with the given labels): ponder_episodes_total,
// ponder_samples_received_total, ponder_samples_dropped_total,
// ponder_traces_total, ponder_updates_total, ponder_skipped_updates_total,
// ponder_weights_version, ponder_recent_mean_return, ponder_budget_seconds,
// ponder_budget_spent_seconds and ponder_budget_left_seconds (label kind),
// ponder_process_seconds_total (labels process, category, clock),
// ponder_actors_admitted_total, ponder_actors_departed_total,
// ponder_actors_refused_total, ponder_bad_messages_total,
// ponder_checkpoint_failures_total, ponder_run_state (label state, 1 for the
// run's). docs/metrics.md says what each counts.
#ifndef PONDER_METRICS_RUN_METRICS_H_
#define PONDER_METRICS_RUN_METRICS_H_

#include <cstdint>

#include "metrics/metric_families.h"
#include "rundir/records.h"

namespace ponder {

// Whichever records there are: a family whose record is missing is left
// out (a live run in a sweep has only its progress).
struct RunMetricsInputs {
  const RunProgress* progress = nullptr;
  // The counts: summary.json's, or the learner's so far.
  const RunSummary* summary = nullptr;
  // Where each process's time went: budget.json's, or so far.
  const BudgetReport* budget = nullptr;
  // Hellos the learner refused (settings that differ, every slot held),
  // which the run's files do not keep; the CURVE handshake's refusals come
  // from the summary.
  int64_t refused_hellos = 0;
};

void AddRunMetrics(const RunMetricsInputs& run, const MetricLabels& labels,
                   MetricFamilies* metrics);

}  // namespace ponder

#endif  // PONDER_METRICS_RUN_METRICS_H_
