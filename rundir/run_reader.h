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
// The endpoint the learner published, without the newline.
absl::StatusOr<std::string> ReadEndpoint(const std::string& run_dir);

// Whether `run_dir` holds a summary.json that says the run finished.
bool RunFinished(const std::string& run_dir);

// Whether a run's learner still works on it, from summary.json and
// progress.json's heartbeat: so that a display shows a dead run as dead, and
// a launcher never starts a second learner into a live run's directory.
enum class Liveness {
  kNotStarted,  // no readable progress.json: nothing ran, or not yet
  kLive,        // a fresh heartbeat from a learner that still runs
  kDead,        // not finished, and its learner ended or vanished
  kFinished,    // summary.json says finished
};
// "not started", "live", "dead", "finished".
const char* LivenessName(Liveness liveness);

// A heartbeat older than this means its learner is gone (it writes one
// about every 0.5 s), wherever it ran.
inline constexpr double kStaleHeartbeatS = 10.0;

struct RunLiveness {
  Liveness liveness = Liveness::kNotStarted;
  // Why, for a person: e.g. "pid 4242 is not running",
  // "no heartbeat for 31 s", "stopped in state done without finishing".
  std::string reason;
  int64_t pid = 0;                      // the learner's, from progress.json
  std::optional<RunProgress> progress;  // as read, if it was
};

// Dead if progress.json's state says the learner ended, if its heartbeat is
// older than `stale_after_s` at `now_unix_s` (wall-clock UNIX seconds), or
// if it ran on this host (RunProgress.host) and its pid no longer runs.
RunLiveness RunLivenessOf(const std::string& run_dir, double now_unix_s,
                          double stale_after_s = kStaleHeartbeatS);
// At the current time.
RunLiveness RunLivenessNow(const std::string& run_dir);

// Whether process `pid` of this host exists and has not ended: a zombie
// (ended, not yet reaped by its parent) has ended.
bool ProcessRuns(int64_t pid);

}  // namespace ponder

#endif  // PONDER_RUNDIR_RUN_READER_H_
