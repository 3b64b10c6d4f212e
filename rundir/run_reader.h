// Reads back what a learner left in a run directory (docs/run_directory.md),
// for `ponder run`'s closing summary, the sweep's tables, the figures and
// tests. Errors name the file (and the key or line).
//
//   PONDER_ASSIGN_OR_RETURN(RunSummary summary, ReadRunSummary(run_dir));
//   if (summary.finished) ...
//   PONDER_ASSIGN_OR_RETURN(BudgetReport budget, ReadBudgetReport(run_dir));
//   PONDER_ASSIGN_OR_RETURN(ExperimentConfig ran, ReadRunConfig(run_dir));
//   if (RunLivenessNow(run_dir).liveness == Liveness::kLive) ...
#ifndef PONDER_RUNDIR_RUN_READER_H_
#define PONDER_RUNDIR_RUN_READER_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/json.h"
#include "rundir/records.h"
#include "settings/experiment_config.h"

namespace ponder {

// NotFound if the run never wrote the file (summary.json: it did not end).
absl::StatusOr<RunSummary> ReadRunSummary(const std::string& run_dir);
absl::StatusOr<RunProgress> ReadRunProgress(const std::string& run_dir);
absl::StatusOr<BudgetReport> ReadBudgetReport(const std::string& run_dir);
// budget_so_far.json: NotFound before the learner's first progress.json
// (and in a run an older build wrote).
absl::StatusOr<BudgetReport> ReadBudgetSoFar(const std::string& run_dir);
absl::StatusOr<std::vector<EpisodeRow>> ReadEpisodes(
    const std::string& run_dir);
absl::StatusOr<std::vector<LearnerRow>> ReadLearnerRows(
    const std::string& run_dir);
// What a run has written so far, while its learner may be appending (or
// after it was killed): the rows of the complete lines. A last line without
// its newline, half written, is left out, and so is a header not yet whole.
absl::StatusOr<std::vector<EpisodeRow>> ReadEpisodesSoFar(
    const std::string& run_dir);
absl::StatusOr<std::vector<LearnerRow>> ReadLearnerRowsSoFar(
    const std::string& run_dir);
// config.json's "settings": the configuration the run had, as in force
// (SettingsFromJson, settings/experiment_settings.h).
absl::StatusOr<ExperimentConfig> ReadRunConfig(const std::string& run_dir);
// The same settings as recorded, each under its key, read as JSON only: for
// comparing them key by key with another run's, even when they would not
// read as a configuration of this binary.
absl::StatusOr<Json> ReadRecordedSettings(const std::string& run_dir);
// config.json's run_id (RunConfig::run_id).
absl::StatusOr<uint64_t> ReadRunId(const std::string& run_dir);
// The endpoint the learner published, without the newline.
absl::StatusOr<std::string> ReadEndpoint(const std::string& run_dir);

// Whether `run_dir` holds a summary.json that says the run finished.
bool RunFinished(const std::string& run_dir);
// Whether it finished but its final checkpoint could not be written (there
// is no checkpoint.bin file): `--resume` runs it again from its last resume
// point to write one.
bool FinishedWithoutCheckpoint(const std::string& run_dir);

// Whether a run's learner still works on it: so that a display shows a dead
// run as dead, and a launcher never starts a second learner into a live
// run's directory. The learner's lock (rundir/run_lock.h) decides; the
// heartbeat in progress.json only informs the reason.
enum class Liveness {
  kNotStarted,  // no lock held and no readable progress.json: nothing ran
  kLive,        // a learner holds the run's lock
  kDead,        // not finished, and no learner holds its lock
  kFinished,    // summary.json says finished
};
// "not started", "live", "dead", "finished".
const char* LivenessName(Liveness liveness);

struct RunLiveness {
  Liveness liveness = Liveness::kNotStarted;
  // Why, for a person: e.g. "pid 4242 on host-a holds runs/x/learner.lock
  // (last heartbeat 31 s ago)", "no learner holds runs/x/learner.lock; its
  // last one stopped in state done without finishing".
  std::string reason;
  int64_t pid = 0;                      // the learner's, from progress.json
  std::optional<RunProgress> progress;  // as read, if it was
};

// The heartbeat's age is taken at `now_unix_s` (wall-clock UNIX seconds).
RunLiveness RunLivenessOf(const std::string& run_dir, double now_unix_s);
// At the current time.
RunLiveness RunLivenessNow(const std::string& run_dir);

}  // namespace ponder

#endif  // PONDER_RUNDIR_RUN_READER_H_
