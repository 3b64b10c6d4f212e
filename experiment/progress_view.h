// Shows a run to a person: its progress.json (docs/run_directory.md) as the
// line `ponder run` keeps up to date (a bar for the budget, episodes, recent
// mean return, traces/s, updates/s and the weights version), and its
// summary.json as the closing lines; and, for a sweep, each run's standing
// from its heartbeat (rundir/run_reader.h), so a dead run reads as dead.
//
//   PONDER_ASSIGN_OR_RETURN(RunProgress progress, ReadRunProgress(run_dir));
//   std::string line = FormatProgressLine(progress, /*bar_width=*/24);
//
// On a terminal the caller rewrites one line in place ("\r" + line + erase
// to end of line); otherwise it prints the line every few seconds.
#ifndef PONDER_EXPERIMENT_PROGRESS_VIEW_H_
#define PONDER_EXPERIMENT_PROGRESS_VIEW_H_

#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "rundir/records.h"
#include "rundir/run_reader.h"

namespace ponder {

// One line, no newline, e.g.
// "[#########...............]  21.0/60 s wall | 40 episodes | return 120.5 |
//  51.0k traces/s | 900 updates/s | weights v41".
std::string FormatProgressLine(const RunProgress& progress, int bar_width);

// Several lines: final performance, episodes, steps, traces, updates,
// overshoot, dropped samples and bad messages.
std::string FormatRunSummary(const RunSummary& summary);

// Where a run of a sweep stands, for the sweep's line: "12/20 s" while its
// learner is live, "starting" before it writes progress, "finished", or
// "dead: REASON" when it stopped unfinished or its learner vanished.
std::string FormatRunStanding(const RunLiveness& liveness);

// "[####......]" filled in proportion to `fraction` (clamped to [0, 1]).
std::string ProgressBar(double fraction, int width);

// 51000 -> "51.0k", 2.5e6 -> "2.50M", 900 -> "900".
std::string HumanRate(double value);

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_PROGRESS_VIEW_H_
