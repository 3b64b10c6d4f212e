// Turns a run's progress.json (docs/run_directory.md) into the line
// `ponder run` shows: a bar for the budget, episodes, recent mean return,
// traces/s, updates/s and the weights version.
//
//   PONDER_ASSIGN_OR_RETURN(RunProgress progress, ParseRunProgress(json));
//   std::string line = FormatProgressLine(progress, /*bar_width=*/24);
//
// On a terminal the caller rewrites one line in place ("\r" + line + erase
// to end of line); otherwise it prints the line every few seconds.
#ifndef PONDER_EXPERIMENT_PROGRESS_VIEW_H_
#define PONDER_EXPERIMENT_PROGRESS_VIEW_H_

#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "common/json.h"

namespace ponder {

struct RunProgress {
  double time_s = 0.0;    // seconds into the budget
  double budget_s = 0.0;  // the whole budget
  std::string budget_kind = "wall";
  int64_t episodes = 0;
  std::optional<double> recent_mean_return;  // none before an episode ends
  double traces_per_s = 0.0;
  double updates_per_s = 0.0;
  int64_t weights_version = 0;
  int actors_joined = 0;
  int actors_expected = 0;
  std::string state;  // waiting_for_actors, running, finishing, done, failed
};

// Reads the fields of progress.json. A missing optional field keeps its
// default; a missing or mistyped `state`, `time_s` or `budget_s` is an
// error naming it (the learner is then mid-write or not a Ponder learner).
absl::StatusOr<RunProgress> ParseRunProgress(const Json& json);

// One line, no newline, e.g.
// "[#########...............]  21.0/60 s wall | 40 episodes | return 120.5 |
//  51.0k traces/s | 900 updates/s | weights v41".
std::string FormatProgressLine(const RunProgress& progress, int bar_width);

// "[####......]" filled in proportion to `fraction` (clamped to [0, 1]).
std::string ProgressBar(double fraction, int width);

// 51000 -> "51.0k", 2.5e6 -> "2.50M", 900 -> "900".
std::string HumanRate(double value);

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_PROGRESS_VIEW_H_
