// The sweep directory's tables: sweep.csv (one row per finished run, with
// its budget's statistics) and results.md (per planning rule and n_mcts:
// mean and standard error over seeds of the final performance, the best
// marked, the realised traces per step and, for an adaptive rule, the
// fixed-budget curve at those traces, episodes and real steps per run, the
// bootstrap interval of the mean and the paired difference to the best with
// its interval, the recommendation, and where the time went), written by
// `ponder sweep` from the rows experiment/sweep_report.h aggregates.
//
//   PONDER_RETURN_IF_ERROR(WriteSweepCsv(sweep_dir, runs, rows));
//   PONDER_RETURN_IF_ERROR(
//       WriteResultsMarkdown(sweep_dir, spec, rows, runs, notes));
//   std::printf("%s", ResultsTable(rows).c_str());  // results.md's table
#ifndef PONDER_SWEEPDIR_SWEEP_TABLES_H_
#define PONDER_SWEEPDIR_SWEEP_TABLES_H_

#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "budget/time_ledger.h"
#include "rundir/records.h"
#include "sweepdir/sweep_records.h"
#include "sweepdir/sweep_statistics.h"

namespace ponder {

struct RunRecord {
  SweepRun run;
  std::string dir;  // SweepDirectory::RunFolder(run.Name()): "runs/n8-s1"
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
  // Against the best row, paired by seed (sweepdir/sweep_statistics.h).
  BudgetStatistics statistics;
};

// sweep.csv's header, in column order.
const std::vector<std::string>& SweepCsvColumns();

// `sweep_dir`/sweep.csv: one row per run of `runs`, in their order, each
// with its row of `rows` (AggregateByBudget(runs)): the run's difference to
// the best row's run of the same seed, and its row's statistics.
absl::Status WriteSweepCsv(const std::string& sweep_dir,
                           const std::vector<RunRecord>& runs,
                           const std::vector<BudgetRow>& rows);

// results.md's table of final performance: a header line, the separator and
// one line per row of `rows`, each ending in a newline; what `ponder sweep`
// prints when it finishes.
std::string ResultsTable(const std::vector<BudgetRow>& rows);

// `sweep_dir`/results.md. `notes` are printed under the title (e.g. how the
// runs shared the machine); the recommendation (sweepdir/recommendation.h)
// follows the table.
absl::Status WriteResultsMarkdown(const std::string& sweep_dir,
                                  const SweepConfig& spec,
                                  const std::vector<BudgetRow>& rows,
                                  const std::vector<RunRecord>& runs,
                                  const std::vector<std::string>& notes);

}  // namespace ponder

#endif  // PONDER_SWEEPDIR_SWEEP_TABLES_H_
