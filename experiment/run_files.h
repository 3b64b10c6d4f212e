// Reads the end-of-run files a learner leaves (docs/run_directory.md):
// summary.json and budget.json, for `ponder run`'s closing summary and the
// sweep's tables.
//
//   PONDER_ASSIGN_OR_RETURN(RunSummary summary, ReadRunSummary(run_dir));
//   if (summary.finished) ...
//   PONDER_ASSIGN_OR_RETURN(TimeSplit split, ReadTimeSplit(run_dir, "wall"));
#ifndef PONDER_EXPERIMENT_RUN_FILES_H_
#define PONDER_EXPERIMENT_RUN_FILES_H_

#include <cstdint>
#include <optional>
#include <string>

#include "absl/status/statusor.h"

namespace ponder {

struct RunSummary {
  std::string env;
  int n_mcts = 0;
  uint64_t seed = 0;
  std::string schedule;
  double budget_s = 0.0;
  std::string budget_kind;
  // The paper's figure: mean return of the episodes that finished in the
  // last 15% of the budget; none if no episode did.
  std::optional<double> final_performance;
  int64_t final_window_episodes = 0;
  int64_t episodes = 0;
  int64_t unfinished_episodes = 0;
  int64_t real_steps = 0;
  int64_t traces = 0;
  int64_t updates = 0;
  int64_t weights_version = 0;
  int64_t samples_received = 0;
  int64_t samples_dropped = 0;
  int64_t bad_messages = 0;
  double overshoot_s = 0.0;
  bool finished = false;
};

// Seconds per ledger category, summed over the run's processes.
struct TimeSplit {
  double plan = 0.0;
  double act = 0.0;
  double learn = 0.0;
  double messaging = 0.0;
  double waiting = 0.0;
  double other = 0.0;
  double total = 0.0;
};

// `run_dir`/summary.json. NotFound if the run never wrote one (it did not
// end); InvalidArgument naming the file and key if it is malformed.
absl::StatusOr<RunSummary> ReadRunSummary(const std::string& run_dir);

// The "total" ledger of `run_dir`/budget.json in the given clock ("wall" or
// "cpu").
absl::StatusOr<TimeSplit> ReadTimeSplit(const std::string& run_dir,
                                        const std::string& clock);

// Whether `run_dir` holds a summary.json that says the run finished.
bool RunFinished(const std::string& run_dir);

// Several lines for a person: final performance, episodes, steps, traces,
// updates, overshoot, dropped samples and bad messages.
std::string FormatRunSummary(const RunSummary& summary);

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_RUN_FILES_H_
