// Aggregates a sweep's finished runs into sweep.csv (one row per run) and
// results.md (per planning rule and n_mcts: mean and standard error over
// seeds of the final performance, the best marked, the realised traces per
// step and, for an adaptive rule, the fixed-budget curve at those traces,
// episodes and real steps per run, and where the time went).
//
//   PONDER_ASSIGN_OR_RETURN(std::vector<RunRecord> runs,
//                           CollectFinishedRuns(sweep_dir, spec));
//   std::vector<BudgetRow> rows = AggregateByBudget(runs);
//   PONDER_RETURN_IF_ERROR(WriteSweepCsv(sweep_dir + "/sweep.csv", runs));
//   PONDER_RETURN_IF_ERROR(WriteResultsMarkdown(sweep_dir + "/results.md",
//                                               spec, rows, runs, notes));
#ifndef PONDER_EXPERIMENT_SWEEP_REPORT_H_
#define PONDER_EXPERIMENT_SWEEP_REPORT_H_

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/time_ledger.h"
#include "experiment/sweep_config.h"
#include "rundir/records.h"

namespace ponder {

struct RunRecord {
  SweepRun run;
  std::string dir;  // relative to the sweep directory, e.g. "runs/n8-s1"
  RunSummary summary;
  // Mean traces per real step: summary.json's traces_per_step.mean, or
  // n_mcts for a fixed run whose summary predates that entry.
  std::optional<double> traces_per_step;
  // Seconds per category, over all processes, in the clock the budget
  // charges (wall, cpu, modeled).
  CategorySeconds split;
  // What the run cost in reality, over all its processes (results.md only:
  // sweep.csv stays a function of the settings under a modeled budget).
  double real_wall_s = 0.0;
  double real_cpu_s = 0.0;
};

// One line of the results table.
struct BudgetRow {
  std::string planning = kFixedPlanning;
  int n_mcts = 0;  // 0 for the rule `paper`
  int runs = 0;    // finished runs aggregated
  // Over the runs whose final window held an episode; none if no run's did.
  std::optional<double> mean_final;
  std::optional<double> standard_error;  // needs two such runs
  int runs_with_final = 0;
  // Mean over the runs that have it.
  std::optional<double> mean_traces_per_step;
  // An adaptive rule's row: the fixed rows' final performance at this row's
  // mean traces per step (FixedCurveAt); none outside the fixed grid.
  std::optional<double> fixed_at_same_traces;
  double mean_episodes = 0.0;
  double mean_real_steps = 0.0;
  CategorySeconds mean_split;  // seconds per run
  double mean_real_wall_s = 0.0;
  double mean_real_cpu_s = 0.0;
  bool best = false;  // highest mean_final of the table
};

// The index and name ("3 n8-s2") of every run of `spec` without a finished
// summary under `sweep_dir`/runs, in grid order.
std::vector<std::string> UnfinishedRuns(const std::string& sweep_dir,
                                        const SweepConfig& spec);

// The finished runs of `spec` under `sweep_dir`/runs, in spec order. A run
// without a finished summary is left out; a finished run whose files do not
// parse is an error naming the file.
absl::StatusOr<std::vector<RunRecord>> CollectFinishedRuns(
    const std::string& sweep_dir, const SweepConfig& spec);

// One row per (rule, n_mcts) present in `runs`: rules in the order they
// first appear, n_mcts ascending; marks the best and fills in
// fixed_at_same_traces.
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

absl::Status WriteSweepCsv(const std::string& path,
                           const std::vector<RunRecord>& runs);

// `notes` are printed under the title (e.g. how the runs shared the
// machine).
absl::Status WriteResultsMarkdown(const std::string& path,
                                  const SweepConfig& spec,
                                  const std::vector<BudgetRow>& rows,
                                  const std::vector<RunRecord>& runs,
                                  const std::vector<std::string>& notes);

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_SWEEP_REPORT_H_
