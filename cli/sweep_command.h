// The parts of `ponder sweep` (cli/sweep_command.cc) that `ponder tune`
// runs too, so both read the same flags, share a sweep directory the same
// way and write the same tables (which `ponder compare` writes too): the
// sweep's flags with its presets, the runs' budget, --parallel and whether it
// is fair, the locked sweep directory, the runner's options, the tables and the
// figures.
//
//   PONDER_ASSIGN_OR_RETURN(ValidatedSweep sweep, ReadSweepFlags());
//   PONDER_ASSIGN_OR_RETURN(SweepLock lock, PrepareSweepDir(dir, sweep.spec));
//   SweepRunnerOptions options = RunnerOptions(dir, sweep, parallel);
//   ... RunSweep(options) ...
//   PONDER_RETURN_IF_ERROR(WriteTables(dir, sweep.spec, options.runs,
//                                      {note}, "rerun it"));
#ifndef PONDER_CLI_SWEEP_COMMAND_H_
#define PONDER_CLI_SWEEP_COMMAND_H_

#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "budget/budget_meter.h"
#include "experiment/sweep_runner.h"
#include "settings/experiment_config.h"
#include "sweepdir/sweep_lock.h"
#include "sweepdir/sweep_records.h"
#include "sweepdir/sweep_tables.h"

namespace ponder::cli {

struct ValidatedSweep {
  SweepConfig spec;
  ExperimentConfig base;  // every run's configuration but rule, n_mcts, seed
};

// The flags of a command that reads ReadSweepFlags(): the experiment's but
// --seed, the sweep's shared ones (--out, --parallel, --preset,
// --budget_scale, --plot), then `extra`.
std::vector<std::string_view> SweepFlagNames(
    std::initializer_list<std::string_view> extra);

// The flags, read once: a preset fills in what the command line did not
// give, the budget is scaled, and the base configuration validated.
absl::StatusOr<ValidatedSweep> ReadSweepFlags();

// What the runs' budget charges (a meter that counts nothing here).
std::unique_ptr<BudgetMeter> RunsBudget(const ExperimentConfig& config);

// --parallel as a number of runs at a time.
absl::StatusOr<int> ResolveParallel(const std::string& text,
                                    const ExperimentConfig& config);

// Whether --parallel is fair here; the sentence results.md records.
absl::StatusOr<std::string> FairnessNote(int parallel,
                                         const ExperimentConfig& config);

// A new sweep directory, or one this sweep's settings have run in before,
// locked for this process's lifetime; writes `spec` as its sweep.json.
absl::StatusOr<SweepLock> PrepareSweepDir(const std::string& dir,
                                          const SweepConfig& spec);

// The runner's options for every run of `sweep` in `dir`, `parallel` at a
// time, shown on stdout.
SweepRunnerOptions RunnerOptions(const std::string& dir,
                                 const ValidatedSweep& sweep, int parallel);

// sweep.csv and results.md of the finished runs among `grid` (runs of
// `spec`), with `notes` under results.md's title and, if some of `grid` are
// unfinished, a note saying so and `finish_hint`; prints results.md's table
// of final performance and the recommendation.
absl::Status WriteTables(const std::string& dir, const SweepConfig& spec,
                         const std::vector<SweepRun>& grid,
                         std::vector<std::string> notes,
                         const std::string& finish_hint);

// The same of the finished runs `runs` (of `spec`, or of a combination of
// sweeps that `spec` describes), with `notes` under results.md's title.
absl::Status WriteRunTables(const std::string& dir, const SweepConfig& spec,
                            const std::vector<RunRecord>& runs,
                            const std::vector<std::string>& notes);

// The figures, unless --noplot.
absl::Status WriteSweepFigures(const std::string& dir);

}  // namespace ponder::cli

#endif  // PONDER_CLI_SWEEP_COMMAND_H_
