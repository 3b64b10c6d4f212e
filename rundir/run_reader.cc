#include "rundir/run_reader.h"

#include <filesystem>
#include <system_error>

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "common/file_util.h"
#include "common/json.h"
#include "common/status_macros.h"
#include "rundir/csv_rows.h"
#include "rundir/run_directory.h"
#include "rundir/run_lock.h"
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

absl::StatusOr<BudgetReport> ReadBudgetSoFar(const std::string& run_dir) {
  return ReadRecord<BudgetReport>(RunDirectory(run_dir).budget_so_far());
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

absl::StatusOr<uint64_t> ReadRunId(const std::string& run_dir) {
  const std::string path = RunDirectory(run_dir).config();
  PONDER_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  absl::StatusOr<Json> json = ParseJson(text);
  if (!json.ok()) return InFile(path, json.status());
  absl::StatusOr<std::string> hex = JsonGet<std::string>(*json, "run_id");
  if (!hex.ok()) return InFile(path, hex.status());
  uint64_t id = 0;
  if (!absl::SimpleHexAtoi(*hex, &id) || id == 0) {
    return absl::DataLossError(
        absl::StrCat(path, ": run_id is not a run's id: '", *hex, "'"));
  }
  return id;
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

bool FinishedWithoutCheckpoint(const std::string& run_dir) {
  std::error_code error;
  return RunFinished(run_dir) &&
         !std::filesystem::is_regular_file(
             RunDirectory(run_dir).final_checkpoint(), error);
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

RunLiveness RunLivenessOf(const std::string& run_dir, double now_unix_s) {
  // Progress first: the learner writes the summary before its last progress,
  // so a final state read here comes with the summary that preceded it.
  absl::StatusOr<RunProgress> progress = ReadRunProgress(run_dir);
  if (RunFinished(run_dir)) {
    return {.liveness = Liveness::kFinished,
            .reason = "summary.json says finished",
            .pid = 0,
            .progress = std::nullopt};
  }
  std::string heartbeat;
  if (progress.ok()) {
    heartbeat = absl::StrFormat(
        "last heartbeat from pid %d on %s %.0f s ago, in state %s",
        progress->pid, progress->host, now_unix_s - progress->heartbeat_unix_s,
        RunStateName(progress->state));
  }
  const std::string lock = RunDirectory(run_dir).lock();
  if (std::optional<std::string> holder = RunLockHolder(run_dir)) {
    return {
        .liveness = Liveness::kLive,
        .reason = absl::StrCat(*holder, " holds ", lock,
                               heartbeat.empty() ? "" : "; ", heartbeat),
        .pid = progress.ok() ? progress->pid : 0,
        .progress = progress.ok() ? std::optional(*progress) : std::nullopt};
  }
  if (!progress.ok()) {
    return {.liveness = Liveness::kNotStarted,
            .reason = std::string(progress.status().message()),
            .pid = 0,
            .progress = std::nullopt};
  }
  return {
      .liveness = Liveness::kDead,
      .reason = absl::StrCat("no learner holds ", lock, " (", heartbeat, ")"),
      .pid = progress->pid,
      .progress = *progress};
}

RunLiveness RunLivenessNow(const std::string& run_dir) {
  return RunLivenessOf(run_dir,
                       absl::ToDoubleSeconds(absl::Now() - absl::UnixEpoch()));
}

}  // namespace ponder
