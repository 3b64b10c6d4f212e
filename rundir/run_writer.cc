#include "rundir/run_writer.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "common/file_util.h"
#include "common/shortest_decimal.h"
#include "common/status_macros.h"
#include "rundir/csv_rows.h"

namespace ponder {
namespace {

absl::StatusOr<FILE*> OpenCsv(const std::string& path,
                              const std::vector<std::string>& columns) {
  FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) {
    return absl::UnavailableError(
        absl::StrCat("cannot write ", path, ": ", std::strerror(errno)));
  }
  std::fputs(CsvHeader(columns).c_str(), file);
  std::fflush(file);
  return file;
}

absl::Status WriteJsonFile(const std::string& path, const Json& json) {
  return WriteFileAtomically(path, DumpJson(json) + "\n");
}

}  // namespace

absl::StatusOr<std::unique_ptr<RunWriter>> RunWriter::Create(
    const std::string& dir, const Json& config) {
  const RunDirectory directory(dir);
  std::error_code error;
  std::filesystem::create_directories(directory.checkpoints(), error);
  if (error) {
    return absl::UnavailableError(absl::StrCat(
        "cannot create the run directory --out=", dir, ": ", error.message()));
  }
  PONDER_RETURN_IF_ERROR(WriteJsonFile(directory.config(), config));
  PONDER_ASSIGN_OR_RETURN(FILE * episodes,
                          OpenCsv(directory.episodes(), EpisodeColumns()));
  absl::StatusOr<FILE*> learner =
      OpenCsv(directory.learner(), LearnerColumns());
  if (!learner.ok()) {
    std::fclose(episodes);
    return learner.status();
  }
  return std::unique_ptr<RunWriter>(new RunWriter(dir, episodes, *learner));
}

RunWriter::~RunWriter() {
  std::fclose(episodes_);
  std::fclose(learner_);
}

absl::Status RunWriter::AppendLine(FILE* file, const std::string& line) {
  if (std::fputs(line.c_str(), file) < 0 || std::fflush(file) != 0) {
    return absl::UnavailableError(absl::StrCat("cannot append to a CSV in ",
                                               directory_.dir(), ": ",
                                               std::strerror(errno)));
  }
  return absl::OkStatus();
}

absl::Status RunWriter::AppendEpisode(const EpisodeRow& row) {
  return AppendLine(episodes_, FormatRow(row));
}

absl::Status RunWriter::AppendLearner(const LearnerRow& row) {
  return AppendLine(learner_, FormatRow(row));
}

absl::Status RunWriter::WriteProgress(const RunProgress& progress) {
  RunProgress beating = progress;
  beating.heartbeat_unix_s =
      absl::ToDoubleSeconds(absl::Now() - absl::UnixEpoch());
  beating.pid = getpid();
  beating.host = host_;
  return WriteJsonFile(directory_.progress(), ToJson(beating));
}

absl::Status RunWriter::WriteSummary(const RunSummary& summary) {
  return WriteJsonFile(directory_.summary(), ToJson(summary));
}

absl::Status RunWriter::WriteBudget(const BudgetReport& budget) {
  return WriteJsonFile(directory_.budget(), ToJson(budget));
}

absl::Status RunWriter::WriteEndpoint(const std::string& endpoint) {
  return WriteFileAtomically(directory_.endpoint(), endpoint + "\n");
}

absl::Status RunWriter::WriteStates(const std::string& path,
                                    const std::vector<const Sample*>& states) {
  std::string csv;
  if (!states.empty()) {
    for (size_t i = 0; i < states.front()->observation.size(); ++i) {
      absl::StrAppend(&csv, i == 0 ? "" : ",", "o", i);
    }
    csv += '\n';
  }
  for (const Sample* state : states) {
    for (size_t j = 0; j < state->observation.size(); ++j) {
      if (j > 0) csv += ',';
      csv += ShortestDecimal(state->observation[j]);
    }
    csv += '\n';
  }
  return WriteFileAtomically(path, csv);
}

}  // namespace ponder
