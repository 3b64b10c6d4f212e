// The end-of-run records a learner writes: budget.json (where every
// process's time went) and summary.json (what the run achieved).
//
//   RunReportInputs inputs{.config = config, .parts = parts, ...};
//   PONDER_RETURN_IF_ERROR(writer->WriteBudget(MakeBudgetReport(inputs)));
//   PONDER_RETURN_IF_ERROR(writer->WriteSummary(MakeRunSummary(inputs)));
#ifndef PONDER_LEARNER_RUN_REPORT_H_
#define PONDER_LEARNER_RUN_REPORT_H_

#include <cstdint>

#include "budget/budget_meter.h"
#include "budget/time_ledger.h"
#include "settings/experiment_config.h"
#include "learner/actor_roster.h"
#include "learner/learner_parts.h"
#include "learner/run_statistics.h"
#include "rundir/records.h"
#include "settings/experiment_config.h"

namespace ponder {

struct RunReportInputs {
  const ExperimentConfig& config;
  const LearnerParts& parts;
  const BudgetMeter& budget;
  LedgerTotals ledger;  // the learner's own
  const ActorRoster& roster;
  const RunStatistics& stats;
  uint64_t weights_version = 0;
  double elapsed_s = 0.0;  // budget used when the run ended
  int64_t checkpoint_failures = 0;
  int64_t refused_connections = 0;  // CURVE handshakes, over the whole run
};

BudgetReport MakeBudgetReport(const RunReportInputs& in);
// Everything but `finished`, which only the session knows.
RunSummary MakeRunSummary(const RunReportInputs& in);

}  // namespace ponder

#endif  // PONDER_LEARNER_RUN_REPORT_H_
