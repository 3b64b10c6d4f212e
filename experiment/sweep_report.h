// Aggregates a sweep's finished runs into the rows of its tables
// (sweepdir/sweep_tables.h writes them): one RunRecord per run, one
// BudgetRow per planning rule and n_mcts (mean and standard error over seeds
// of the final performance, the best marked, the realised traces per step
// and, for an adaptive rule, the fixed-budget curve at those traces; the
// bootstrap intervals and paired differences to the best).
//
//   PONDER_ASSIGN_OR_RETURN(std::vector<RunRecord> runs,
//                           CollectFinishedRuns(sweep_dir, spec));
//   std::vector<BudgetRow> rows = AggregateByBudget(runs);
//   PONDER_RETURN_IF_ERROR(WriteSweepCsv(sweep_dir, runs, rows));
#ifndef PONDER_EXPERIMENT_SWEEP_REPORT_H_
#define PONDER_EXPERIMENT_SWEEP_REPORT_H_

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "budget/time_ledger.h"
#include "sweepdir/sweep_records.h"
#include "sweepdir/sweep_tables.h"

namespace ponder {

// The index and name ("3 n8-s2") of every run of `spec` without a finished
// summary in `sweep_dir`, in grid order.
std::vector<std::string> UnfinishedRuns(const std::string& sweep_dir,
                                        const SweepConfig& spec);

// The finished runs of `spec` in `sweep_dir`, in spec order. A run
// without a finished summary is left out; a finished run whose files do not
// parse is an error naming the file.
absl::StatusOr<std::vector<RunRecord>> CollectFinishedRuns(
    const std::string& sweep_dir, const SweepConfig& spec);
// The same for some of a spec's runs (`ponder tune`'s), in their order.
absl::StatusOr<std::vector<RunRecord>> CollectFinishedRuns(
    const std::string& sweep_dir, const std::vector<SweepRun>& runs);

// One row per (rule, n_mcts) present in `runs`: rules in the order they
// first appear, n_mcts ascending; marks the best and fills in
// fixed_at_same_traces and each row's statistics against the best (paired
// by seed, sweepdir/sweep_statistics.h).
std::vector<BudgetRow> AggregateByBudget(const std::vector<RunRecord>& runs);

// The fixed-budget curve of `rows` (the fixed rows' mean final performance
// against n_mcts) at `traces` traces per step: linear in log n between the
// neighbouring fixed grid points (a grid point's own value at it); none
// outside the grid.
std::optional<double> FixedCurveAt(const std::vector<BudgetRow>& rows,
                                   double traces);

// Sample mean and standard error (sample standard deviation / sqrt(n));
// the error is none for fewer than two values.
struct MeanAndError {
  double mean = 0.0;
  std::optional<double> standard_error;
};
MeanAndError MeanWithError(const std::vector<double>& values);

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_SWEEP_REPORT_H_
