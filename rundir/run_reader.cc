#include "rundir/run_reader.h"

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "common/experiment_settings.h"
#include "common/file_util.h"
#include "common/json.h"
#include "common/status_macros.h"
#include "rundir/csv_rows.h"
#include "rundir/run_directory.h"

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

template <typename Rows, typename Parse>
absl::StatusOr<Rows> ReadRows(const std::string& path, Parse parse) {
  PONDER_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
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

absl::StatusOr<ExperimentConfig> ReadRunConfig(const std::string& run_dir) {
  const std::string path = RunDirectory(run_dir).config();
  PONDER_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  absl::StatusOr<Json> json = ParseJson(text);
  if (!json.ok()) return InFile(path, json.status());
  absl::StatusOr<const Json*> settings = JsonGetObject(*json, "settings");
  if (!settings.ok()) return InFile(path, settings.status());
  absl::StatusOr<ExperimentConfig> config = SettingsFromJson(**settings);
  if (!config.ok()) return InFile(path, config.status());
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

}  // namespace ponder
