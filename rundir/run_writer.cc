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

// Keeps the header and the first `rows` rows of the CSV at `path`, then
// opens it for appending.
absl::StatusOr<FILE*> TruncateCsv(const std::string& path, int64_t rows) {
  PONDER_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  size_t end = 0;
  for (int64_t line = 0; line <= rows; ++line) {
    const size_t newline = text.find('\n', end);
    if (newline == std::string::npos) {
      return absl::DataLossError(absl::StrCat(
          path, " holds fewer than the ", rows,
          " rows its resume point recorded: the run cannot be resumed"));
    }
    end = newline + 1;
  }
  text.resize(end);
  PONDER_RETURN_IF_ERROR(WriteFileAtomically(path, text));
  FILE* file = std::fopen(path.c_str(), "a");
  if (file == nullptr) {
    return absl::UnavailableError(
        absl::StrCat("cannot append to ", path, ": ", std::strerror(errno)));
  }
  return file;
}

}  // namespace

absl::StatusOr<std::unique_ptr<RunWriter>> RunWriter::Create(
    const std::string& dir, const RunConfig& config) {
  const RunDirectory directory(dir);
  std::error_code error;
  if (std::filesystem::exists(directory.config(), error)) {
    return absl::AlreadyExistsError(absl::StrCat(
        "--out=", dir,
        " already holds a run; a run never overwrites another: give "
        "--resume to continue it, or choose another --out"));
  }
  std::filesystem::create_directories(directory.checkpoints(), error);
  if (error) {
    return absl::UnavailableError(absl::StrCat(
        "cannot create the run directory --out=", dir, ": ", error.message()));
  }
  PONDER_RETURN_IF_ERROR(WriteJsonFile(directory.config(), ToJson(config)));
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

absl::StatusOr<std::unique_ptr<RunWriter>> RunWriter::Reopen(
    const std::string& dir, int64_t episode_rows, int64_t learner_rows) {
  const RunDirectory directory(dir);
  PONDER_ASSIGN_OR_RETURN(FILE * episodes,
                          TruncateCsv(directory.episodes(), episode_rows));
  absl::StatusOr<FILE*> learner =
      TruncateCsv(directory.learner(), learner_rows);
  if (!learner.ok()) {
    std::fclose(episodes);
    return learner.status();
  }
  return std::unique_ptr<RunWriter>(
      new RunWriter(dir, episodes, *learner, episode_rows, learner_rows));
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
  PONDER_RETURN_IF_ERROR(AppendLine(episodes_, FormatRow(row)));
  ++episode_rows_;
  return absl::OkStatus();
}

absl::Status RunWriter::AppendLearner(const LearnerRow& row) {
  PONDER_RETURN_IF_ERROR(AppendLine(learner_, FormatRow(row)));
  ++learner_rows_;
  return absl::OkStatus();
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
