// Several sweep directories' finished runs as the runs of one sweep, so
// that `ponder compare` writes one table of paired statistics over them
// (sweepdir/sweep_tables.h, as a sweep's own): each directory's runs are
// read by the sweep's reader (sweep_report.h: CollectFinishedRuns), every
// setting whose value differs between the directories' runs becomes an
// extra axis named by the setting (as --grid makes one), and the runs are
// ordered as one sweep of the combined grid orders its own.
//
//   PONDER_RETURN_IF_ERROR(CheckComparisonOut(out, {"sweeps/a", "sweeps/b"}));
//   PONDER_ASSIGN_OR_RETURN(SweepComparison comparison,
//                           CombineSweeps({"sweeps/a", "sweeps/b"}, out));
//   std::vector<BudgetRow> rows = AggregateByBudget(comparison.runs);
//   ... WriteSweepCsv(out, comparison.runs, rows) ...
//
// The settings of kComparedAlike (the environment and what it is, the
// budget and how it is charged) must be the same in every directory: runs
// of other environments or of other costs are no comparison.
#ifndef PONDER_EXPERIMENT_SWEEP_COMPARISON_H_
#define PONDER_EXPERIMENT_SWEEP_COMPARISON_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "sweepdir/sweep_records.h"
#include "sweepdir/sweep_tables.h"

namespace ponder {

// Settings that must have the same values in every compared directory.
inline constexpr const char* kComparedAlike[] = {
    "env",     "env_options", "env_file_hash", "time_limit",  "reward",
    "episode", "budget",      "budget_kind",   "cost_profile"};

struct SweepComparison {
  // The combined sweep: the settings every run shares, an axis per setting
  // that differs (its values in order of first appearance, directory by
  // directory), the rules in that order, every n_mcts and seed.
  SweepConfig spec;
  // Every directory's finished runs with the combined axes, in the combined
  // grid's order; `dir` is the run's folder relative to the output
  // directory. A run found in two directories with the same results once.
  std::vector<RunRecord> runs;
  // For results.md: the source directories, the settings that became
  // axes, the runs that have not finished.
  std::vector<std::string> notes;
  // What the notes say of the unfinished runs, for the terminal; empty if
  // every run finished.
  std::string unfinished;
};

// The finished runs of the sweep directories `sweep_dirs` as one sweep's,
// written into `out_dir`. Errors: a directory without sweep.json (not a
// sweep directory) or whose settings do not read, a setting of
// kComparedAlike that differs (naming it and both values), one run (same
// axes, rule, n_mcts and seed) in two directories with different results
// (naming both), no finished run at all.
absl::StatusOr<SweepComparison> CombineSweeps(
    const std::vector<std::string>& sweep_dirs, const std::string& out_dir);

// OK if `out` may take the tables of a comparison of `sweep_dirs`: a new or
// empty folder, or one that holds an earlier comparison (compare.json),
// and neither one of the sweeps nor inside one (they stay as they are).
absl::Status CheckComparisonOut(const std::string& out,
                                const std::vector<std::string>& sweep_dirs);

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_SWEEP_COMPARISON_H_
