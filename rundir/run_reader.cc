#include "rundir/run_reader.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "common/file_util.h"
#include "common/json.h"
#include "common/status_macros.h"
#include "rundir/csv_rows.h"
#include "rundir/run_directory.h"
#include "settings/experiment_settings.h"

namespace ponder {
namespace {

absl::Status InFile(const std::string& path, const absl::Status& status) {
  return absl::Status(status.code(),
                      absl::StrCat(path, ": ", status.message()));
}

template <typename Record>
absl::StatusOr<Record> ReadRecord(const std::string& path) {
  PONDER_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  absl::StatusOr<Json> json = ParseJson(text);
  if (!json.ok()) return InFile(path, json.status());
  Record record;
  if (absl::Status status = FromJson(*json, &record); !status.ok()) {
    return InFile(path, status);
  }
  return record;
}

enum class Lines { kAll, kComplete };

template <typename Rows, typename Parse>
absl::StatusOr<Rows> ReadRows(const std::string& path, Parse parse,
                              Lines lines = Lines::kAll) {
  PONDER_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  if (lines == Lines::kComplete) {
    const size_t last_newline = text.rfind('\n');
    if (last_newline == std::string::npos) return Rows{};
    text.resize(last_newline + 1);
  }
  absl::StatusOr<Rows> rows = parse(text);
  if (!rows.ok()) return InFile(path, rows.status());
  return rows;
}

}  // namespace

absl::StatusOr<RunSummary> ReadRunSummary(const std::string& run_dir) {
  return ReadRecord<RunSummary>(RunDirectory(run_dir).summary());
}

absl::StatusOr<RunProgress> ReadRunProgress(const std::string& run_dir) {
  return ReadRecord<RunProgress>(RunDirectory(run_dir).progress());
}

absl::StatusOr<BudgetReport> ReadBudgetReport(const std::string& run_dir) {
  return ReadRecord<BudgetReport>(RunDirectory(run_dir).budget());
}

absl::StatusOr<std::vector<EpisodeRow>> ReadEpisodes(
    const std::string& run_dir) {
  return ReadRows<std::vector<EpisodeRow>>(RunDirectory(run_dir).episodes(),
                                           ParseEpisodesCsv);
}

absl::StatusOr<std::vector<LearnerRow>> ReadLearnerRows(
    const std::string& run_dir) {
  return ReadRows<std::vector<LearnerRow>>(RunDirectory(run_dir).learner(),
                                           ParseLearnerCsv);
}

absl::StatusOr<std::vector<EpisodeRow>> ReadEpisodesSoFar(
    const std::string& run_dir) {
  return ReadRows<std::vector<EpisodeRow>>(RunDirectory(run_dir).episodes(),
                                           ParseEpisodesCsv, Lines::kComplete);
}

absl::StatusOr<std::vector<LearnerRow>> ReadLearnerRowsSoFar(
    const std::string& run_dir) {
  return ReadRows<std::vector<LearnerRow>>(RunDirectory(run_dir).learner(),
                                           ParseLearnerCsv, Lines::kComplete);
}

absl::StatusOr<Json> ReadRecordedSettings(const std::string& run_dir) {
  const std::string path = RunDirectory(run_dir).config();
  PONDER_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  absl::StatusOr<Json> json = ParseJson(text);
  if (!json.ok()) return InFile(path, json.status());
  absl::StatusOr<const Json*> settings = JsonGetObject(*json, "settings");
  if (!settings.ok()) return InFile(path, settings.status());
  return **settings;
}

absl::StatusOr<ExperimentConfig> ReadRunConfig(const std::string& run_dir) {
  PONDER_ASSIGN_OR_RETURN(Json settings, ReadRecordedSettings(run_dir));
  absl::StatusOr<ExperimentConfig> config = SettingsFromJson(settings);
  if (!config.ok()) {
    return InFile(RunDirectory(run_dir).config(), config.status());
  }
  return config;
}

absl::StatusOr<std::string> ReadEndpoint(const std::string& run_dir) {
  const std::string path = RunDirectory(run_dir).endpoint();
  PONDER_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  return std::string(absl::StripAsciiWhitespace(text));
}

bool RunFinished(const std::string& run_dir) {
  absl::StatusOr<RunSummary> summary = ReadRunSummary(run_dir);
  return summary.ok() && summary->finished;
}

const char* LivenessName(Liveness liveness) {
  switch (liveness) {
    case Liveness::kNotStarted:
      return "not started";
    case Liveness::kLive:
      return "live";
    case Liveness::kDead:
      return "dead";
    case Liveness::kFinished:
      return "finished";
  }
  return "unknown";
}

bool ProcessRuns(int64_t pid) {
  if (pid <= 0) return false;
  // Signal 0 only asks whether the process exists; EPERM means it does.
  if (kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return false;
  absl::StatusOr<std::string> stat =
      ReadFile(absl::StrCat("/proc/", pid, "/stat"));
  // Without /proc kill's answer stands; with it, the process just ended.
  if (!stat.ok()) return access("/proc/self/stat", F_OK) != 0;
  // "PID (COMMAND) STATE ...", and COMMAND may hold spaces or parentheses.
  const size_t close = stat->rfind(')');
  return close == std::string::npos || close + 2 >= stat->size() ||
         (*stat)[close + 2] != 'Z';
}

RunLiveness RunLivenessOf(const std::string& run_dir, double now_unix_s,
                          double stale_after_s) {
  // Progress first: the learner writes the summary before its last progress,
  // so a final state read here comes with the summary that preceded it.
  absl::StatusOr<RunProgress> progress = ReadRunProgress(run_dir);
  if (RunFinished(run_dir)) {
    return {.liveness = Liveness::kFinished,
            .reason = "summary.json says finished",
            .pid = 0,
            .progress = std::nullopt};
  }
  if (!progress.ok()) {
    return {.liveness = Liveness::kNotStarted,
            .reason = std::string(progress.status().message()),
            .pid = 0,
            .progress = std::nullopt};
  }
  RunLiveness dead{.liveness = Liveness::kDead,
                   .reason = "",
                   .pid = progress->pid,
                   .progress = *progress};
  if (progress->state == proto::RUN_STATE_DONE ||
      progress->state == proto::RUN_STATE_FAILED) {
    dead.reason = absl::StrCat("its learner stopped (state ",
                               RunStateName(progress->state),
                               ") without finishing the run");
    return dead;
  }
  const double age = now_unix_s - progress->heartbeat_unix_s;
  if (age > stale_after_s) {
    dead.reason = absl::StrFormat(
        "no heartbeat from its learner (pid %d on %s) for %.0f s",
        progress->pid, progress->host, age);
    return dead;
  }
  if (progress->host == ThisHost() && !ProcessRuns(progress->pid)) {
    dead.reason = absl::StrCat("its learner (pid ", progress->pid,
                               ") is no longer running");
    return dead;
  }
  return {.liveness = Liveness::kLive,
          .reason = absl::StrCat("learner pid ", progress->pid, " on ",
                                 progress->host, " is ",
                                 RunStateName(progress->state)),
          .pid = progress->pid,
          .progress = *progress};
}

RunLiveness RunLivenessNow(const std::string& run_dir) {
  return RunLivenessOf(run_dir,
                       absl::ToDoubleSeconds(absl::Now() - absl::UnixEpoch()));
}

}  // namespace ponder
