// Runs the (rule, n_mcts, seed) grid of a sweep, or some of its runs, as
// `ponder run` children, skipping finished runs, and shows overall progress:
// the engine behind `ponder sweep` (which then aggregates with
// sweep_report.h).
//
//   SweepRunnerOptions options;
//   options.out_dir = "sweeps/cartpole";
//   options.base = base;
//   options.runs = SweepConfigFor(base, grid, seeds).Runs();
//   PONDER_ASSIGN_OR_RETURN(SweepRunnerReport report, RunSweep(options));
//
// Run r is `BINARY run --out=DIR ToFlagArgs(*r.ConfigFrom(base))`
// (settings/experiment_settings.h), in DIR = SweepDirectory(out_dir).Run(
// r.Name()) (sweepdir/sweep_directory.h); it logs its own output (plain
// progress lines and its summary) to the sweep directory's RunLog(r.Name()). A
// run counts as done iff its summary.json says finished; any other folder left
// by an earlier invocation is cleared and the run redone from the start (not
// resumed: a rerun of the same seed is the same run, where a resumed one would
// join two processes' halves), but only once its learner's heartbeat says it is
// no longer live (rundir/run_reader.h): the learner of a sweep killed a moment
// ago may still be writing its report. A failed run does not stop the sweep: it
// is reported and redone by the next invocation. The caller holds the sweep's
// lock (sweepdir/sweep_lock.h) for the runs it gives, so no other sweep works
// on them meanwhile. On SIGINT/SIGTERM the running children get SIGINT (they
// stop cleanly and keep what they recorded) and RunSweep returns with
// `interrupted` set.
#ifndef PONDER_EXPERIMENT_SWEEP_RUNNER_H_
#define PONDER_EXPERIMENT_SWEEP_RUNNER_H_

#include <cstdio>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "settings/experiment_config.h"
#include "sweepdir/sweep_records.h"

namespace ponder {

struct SweepRunnerOptions {
  std::string binary = "/proc/self/exe";  // the `ponder` executable
  std::string out_dir;                    // required
  // Every run's configuration but its rule, n_mcts and seed: validated.
  ExperimentConfig base;
  // Required: the runs to do, all of a spec's Runs() or some of them (a spec
  // whose settings are base's).
  std::vector<SweepRun> runs;
  int parallel = 1;  // runs at a time, >= 1
  // Expected seconds of one run before any has been timed here.
  double expected_run_s = 60.0;
  FILE* display = stdout;     // nullptr shows nothing
  bool rewrite_line = false;  // a terminal: one line rewritten in place
  double plain_line_every_s = 10.0;
  double poll_every_s = 0.2;
};

struct SweepRunnerReport {
  int skipped = 0;   // already finished before this invocation
  int finished = 0;  // finished by this invocation
  // "n8-s2: <error>" for runs that failed or did not finish.
  std::vector<std::string> failures;
  bool interrupted = false;
};

absl::StatusOr<SweepRunnerReport> RunSweep(const SweepRunnerOptions& options);

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_SWEEP_RUNNER_H_
