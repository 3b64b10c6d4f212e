// How a learner session's run ends, and what it reports: Stop to the
// actors, their final reports and departures while the run finishes, the
// end of the stop grace, and the records: progress.json and
// budget_so_far.json as the run goes, budget.json and summary.json at its
// end (learner/run_report.h); with --metrics_bind, each progress.json's
// moment also as metrics.
//
//   RunFinishing finishing(config, options, parts, state, ...);
//   finishing.Begin("the budget is spent");  // once the state is FINISHING
//   if (finishing.Over(now)) { /* the state is DONE */ }
//   PONDER_RETURN_IF_ERROR(finishing.Finish());
//
// The run ends at the later of the budget used when finishing began and at
// the newest final report, never at a wait for a dead actor.
#ifndef PONDER_LEARNER_RUN_FINISHING_H_
#define PONDER_LEARNER_RUN_FINISHING_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "budget/budget_meter.h"
#include "budget/time_ledger.h"
#include "common/rate_limited_log.h"
#include "learner/actor_outbox.h"
#include "learner/actor_roster.h"
#include "learner/learner_parts.h"
#include "learner/learner_training.h"
#include "learner/run_checkpoints.h"
#include "learner/run_report.h"
#include "learner/run_statistics.h"
#include "proto/ponder.pb.h"
#include "rundir/records.h"
#include "settings/experiment_config.h"

namespace ponder {

class RunFinishing {
 public:
  // All must outlive it; `state` is the run's, as it changes.
  RunFinishing(const ExperimentConfig& config, const LearnerOptions& options,
               const LearnerParts& parts, const proto::RunState& state,
               TimeLedger* ledger, const BudgetMeter& budget,
               ActorRoster* roster, const RunStatistics& stats,
               const LearnerTraining& training, RunCheckpoints* checkpoints,
               ActorOutbox* outbox);

  // The run stops before its budget is spent (a signal, records that cannot
  // be written): it ends unfinished, with a resume point.
  void MarkStopped() { stopped_ = true; }
  // Finishing begins (the state is FINISHING): Stop to every actor still
  // expected to report.
  void Begin(const std::string& reason);
  // Marks the actors whose connection dropped or that fell silent.
  void DepartLostActors();
  // A final report marks its actor stopped; one departing before the run's
  // end leaves its slot to a replacement.
  void OnLedgerReport(ActorEntry* actor, const proto::LedgerReport& report);
  // While finishing: whether every actor reported or the stop grace is
  // over at wall time `now` (then the actors whose connection dropped
  // unreported departed); the run then ends.
  bool Over(double now);

  // progress.json and budget_so_far.json, every options.progress_every_s
  // of wall time `now`. One that cannot be written (a full disk) is logged
  // and left for the next.
  void WriteProgressIfDue(double now);
  absl::Status WriteProgress(proto::RunState state);
  // The final checkpoint, budget.json, summary.json and progress.json. A
  // checkpoint that fails is logged and counted, not an error: the reports
  // hold the run's result (and a finished run without its final checkpoint
  // can be resumed to write one, rundir/run_reader.h). Reports that cannot
  // be written are, naming why the run was ending.
  absl::Status Finish();
  double overshoot_s() const;

 private:
  // At the end of the stop grace: the actors whose connection dropped while
  // the run finished and that never sent their final report departed.
  void DepartDroppedUnreported();
  RunReportInputs ReportInputs(double elapsed_s) const;
  // --metrics_bind: the run so far (`budget` its report as of now), as the
  // metrics server serves it.
  void PublishMetrics(const RunProgress& progress,
                      const BudgetReport& budget) const;

  const ExperimentConfig& config_;
  const LearnerOptions& options_;
  const LearnerParts& parts_;
  const proto::RunState& state_;
  TimeLedger* ledger_;
  const BudgetMeter& budget_;
  ActorRoster* roster_;
  const RunStatistics& stats_;
  const LearnerTraining& training_;
  RunCheckpoints* checkpoints_;
  ActorOutbox* outbox_;
  bool stopped_ = false;
  std::string reason_;  // why the run is finishing
  RateLimitedLog progress_failures_;
  double next_progress_ = 0.0;
  double finishing_since_ = 0.0;
  // Peers whose connection dropped while the run finished (a final report
  // may still be queued behind the drop).
  std::vector<std::string> dropped_while_finishing_;
  // Budget used when finishing began, and at the newest final report.
  double used_at_finishing_ = 0.0;
  double used_at_last_final_ = 0.0;
  double final_used_ = 0.0;
};

}  // namespace ponder

#endif  // PONDER_LEARNER_RUN_FINISHING_H_
