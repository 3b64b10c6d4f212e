#include "rundir/run_writer.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "common/file_util.h"
#include "common/random_id.h"
#include "common/shortest_decimal.h"
#include "common/status_macros.h"
#include "rundir/csv_rows.h"
#include "rundir/run_reader.h"

namespace ponder {
namespace {

using Csv = RunWriter::Csv;

// What a launcher (logs/), the run's lock and `ponder run --emit=slurm`
// (slurm/: the job, its keys) put into a run directory before its learner
// creates the run.
constexpr const char* kBeforeTheRun[] = {"logs", "learner.lock", "slurm"};

absl::Status WriteJsonFile(const std::string& path, const Json& json) {
  return WriteFileAtomically(path, DumpJson(json) + "\n");
}

absl::Status SymlinkRefused(const std::string& path) {
  return absl::FailedPreconditionError(absl::StrCat(
      path,
      " is a symbolic link; a learner writes only its own files in its run "
      "directory, never through a link: remove it"));
}

// `path` opened with `flags`, never through a symbolic link.
absl::StatusOr<int> OpenRunFile(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd >= 0) return fd;
  if (errno == ELOOP) return SymlinkRefused(path);
  return absl::UnavailableError(
      absl::StrCat("cannot open ", path, ": ", std::strerror(errno)));
}

// The folder at `path` as a real folder, created if missing.
absl::Status RealFolder(const std::string& path) {
  struct stat info;
  if (::lstat(path.c_str(), &info) == 0) {
    if (S_ISLNK(info.st_mode)) return SymlinkRefused(path);
    if (S_ISDIR(info.st_mode)) return absl::OkStatus();
    return absl::FailedPreconditionError(
        absl::StrCat(path, " exists and is not a folder"));
  }
  if (::mkdir(path.c_str(), 0755) != 0) {
    return absl::UnavailableError(
        absl::StrCat("cannot create ", path, ": ", std::strerror(errno)));
  }
  return absl::OkStatus();
}

// Writes what `csv` holds unwritten.
absl::Status WriteOut(Csv& csv) {
  while (!csv.unwritten.empty()) {
    const ssize_t written =
        ::write(csv.fd, csv.unwritten.data(), csv.unwritten.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      return absl::UnavailableError(absl::StrCat(
          "cannot append to ", csv.path, ": ", std::strerror(errno), " (",
          std::count(csv.unwritten.begin(), csv.unwritten.end(), '\n'),
          " row(s) wait to be written)"));
    }
    csv.unwritten.erase(0, static_cast<size_t>(written));
  }
  return absl::OkStatus();
}

void Append(Csv& csv, const std::string& line) {
  csv.unwritten += line;
  csv.checksum.Update(line);
  WriteOut(csv).IgnoreError();  // kept for the next try
}

// A CSV begun anew: its header only, on disk.
absl::StatusOr<std::unique_ptr<Csv>> StartCsv(
    const std::string& path, const std::vector<std::string>& columns) {
  auto csv = std::make_unique<Csv>();
  csv->path = path;
  PONDER_ASSIGN_OR_RETURN(
      csv->fd, OpenRunFile(path, O_WRONLY | O_CREAT | O_TRUNC | O_APPEND));
  Append(*csv, CsvHeader(columns));
  PONDER_RETURN_IF_ERROR(WriteOut(*csv));
  return csv;
}

// The CSV at `path` cut back to the header and the rows `mark` counted,
// which must be the ones it recorded, and open for appending after them.
absl::StatusOr<std::unique_ptr<Csv>> ResumeCsv(const std::string& path,
                                               const CsvMark& mark) {
  auto csv = std::make_unique<Csv>();
  csv->path = path;
  PONDER_ASSIGN_OR_RETURN(csv->fd, OpenRunFile(path, O_RDWR | O_APPEND));
  PONDER_ASSIGN_OR_RETURN(std::string text, ReadOpenFile(csv->fd, path));
  size_t end = 0;
  for (int64_t line = 0; line <= mark.rows; ++line) {
    const size_t newline = text.find('\n', end);
    if (newline == std::string::npos) {
      return absl::DataLossError(absl::StrCat(
          path, " holds fewer than the ", mark.rows,
          " rows its resume point recorded: the run cannot be resumed"));
    }
    end = newline + 1;
  }
  text.resize(end);
  if (Checksum64(text) != mark.checksum) {
    return absl::FailedPreconditionError(absl::StrCat(
        path, " does not hold the ", mark.rows,
        " rows its resume point recorded (their checksum differs: a file "
        "from another run?): the run cannot be resumed from it"));
  }
  if (::ftruncate(csv->fd, static_cast<off_t>(end)) != 0) {
    return absl::UnavailableError(
        absl::StrCat("cannot cut back ", path, ": ", std::strerror(errno)));
  }
  csv->rows = mark.rows;
  csv->checksum.Update(text);
  return csv;
}

// Refused unless `mark` is the run's whose id and settings config.json
// records.
absl::Status CheckMarkIsThisRun(const RunDirectory& directory, uint64_t run_id,
                                const SettingTexts& settings,
                                const RunMark& mark) {
  if (mark.run_id != run_id) {
    return absl::FailedPreconditionError(absl::StrFormat(
        "the resume point %s belongs to another run (run id %016x; this "
        "run's config.json has %016x): a resume point or CSVs copied from "
        "another run cannot continue this one",
        directory.resume_state(), mark.run_id, run_id));
  }
  for (const auto& [name, text] : settings) {
    const auto recorded = mark.settings.find(name);
    const std::string before =
        recorded == mark.settings.end() ? "none" : recorded->second;
    if (before != text) {
      return absl::FailedPreconditionError(absl::StrCat(
          "setting ", name, " is ", text, " in ", directory.config(),
          " but the run's resume point was written with ", before,
          ": config.json was changed after the run began, and a run's "
          "settings never change; restore it to resume"));
    }
  }
  return absl::OkStatus();
}

}  // namespace

RunWriter::RunWriter(std::string dir, uint64_t run_id, SettingTexts settings,
                     std::unique_ptr<Csv> episodes,
                     std::unique_ptr<Csv> learner)
    : directory_(std::move(dir)),
      run_id_(run_id),
      settings_(std::move(settings)),
      episodes_(std::move(episodes)),
      learner_(std::move(learner)),
      host_(ThisHost()) {}

absl::Status RunWriter::CheckNewRunDirectory(const std::string& dir) {
  const RunDirectory directory(dir);
  std::error_code error;
  if (std::filesystem::exists(directory.config(), error)) {
    return absl::AlreadyExistsError(absl::StrCat(
        "--out=", dir,
        " already holds a run; a run never overwrites another: give "
        "--resume to continue it, or choose another --out"));
  }
  for (const std::filesystem::directory_entry& entry :
       std::filesystem::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    if (std::find(std::begin(kBeforeTheRun), std::end(kBeforeTheRun), name) ==
        std::end(kBeforeTheRun)) {
      return absl::FailedPreconditionError(absl::StrCat(
          "--out=", dir, " is not empty and holds no run (it has ", name,
          "); a run is written only into a new or empty directory: choose "
          "another --out"));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<std::unique_ptr<RunWriter>> RunWriter::Create(
    const std::string& dir, const RunConfig& config) {
  const RunDirectory directory(dir);
  PONDER_RETURN_IF_ERROR(CheckNewRunDirectory(dir));
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    return absl::UnavailableError(absl::StrCat(
        "cannot create the run directory --out=", dir, ": ", error.message()));
  }
  PONDER_RETURN_IF_ERROR(RealFolder(directory.checkpoints()));
  RunConfig record = config;
  if (record.run_id == 0) record.run_id = RandomId();
  PONDER_RETURN_IF_ERROR(WriteJsonFile(directory.config(), ToJson(record)));
  PONDER_ASSIGN_OR_RETURN(std::unique_ptr<Csv> episodes,
                          StartCsv(directory.episodes(), EpisodeColumns()));
  PONDER_ASSIGN_OR_RETURN(std::unique_ptr<Csv> learner,
                          StartCsv(directory.learner(), LearnerColumns()));
  return std::unique_ptr<RunWriter>(
      new RunWriter(dir, record.run_id, ToSettingTexts(record.settings),
                    std::move(episodes), std::move(learner)));
}

absl::StatusOr<std::unique_ptr<RunWriter>> RunWriter::Reopen(
    const std::string& dir, const std::optional<RunMark>& mark) {
  const RunDirectory directory(dir);
  PONDER_ASSIGN_OR_RETURN(const uint64_t run_id, ReadRunId(dir));
  PONDER_ASSIGN_OR_RETURN(const ExperimentConfig recorded, ReadRunConfig(dir));
  const SettingTexts settings = ToSettingTexts(recorded);
  PONDER_RETURN_IF_ERROR(RealFolder(directory.checkpoints()));
  std::unique_ptr<Csv> episodes;
  std::unique_ptr<Csv> learner;
  if (mark.has_value()) {
    PONDER_RETURN_IF_ERROR(
        CheckMarkIsThisRun(directory, run_id, settings, *mark));
    PONDER_ASSIGN_OR_RETURN(episodes,
                            ResumeCsv(directory.episodes(), mark->episodes));
    PONDER_ASSIGN_OR_RETURN(learner,
                            ResumeCsv(directory.learner(), mark->learner));
  } else {
    PONDER_ASSIGN_OR_RETURN(episodes,
                            StartCsv(directory.episodes(), EpisodeColumns()));
    PONDER_ASSIGN_OR_RETURN(learner,
                            StartCsv(directory.learner(), LearnerColumns()));
  }
  return std::unique_ptr<RunWriter>(new RunWriter(
      dir, run_id, settings, std::move(episodes), std::move(learner)));
}

RunWriter::~RunWriter() {
  Flush().IgnoreError();  // a disk freed meanwhile takes the last rows
  for (Csv* csv : {episodes_.get(), learner_.get()}) ::close(csv->fd);
}

void RunWriter::AppendEpisode(const EpisodeRow& row) {
  Append(*episodes_, FormatRow(row));
  ++episodes_->rows;
}

void RunWriter::AppendLearner(const LearnerRow& row) {
  Append(*learner_, FormatRow(row));
  ++learner_->rows;
}

absl::Status RunWriter::Flush() {
  absl::Status episodes = WriteOut(*episodes_);
  absl::Status learner = WriteOut(*learner_);
  return episodes.ok() ? learner : episodes;
}

int64_t RunWriter::unwritten_rows() const {
  int64_t rows = 0;
  for (const Csv* csv : {episodes_.get(), learner_.get()}) {
    rows += std::count(csv->unwritten.begin(), csv->unwritten.end(), '\n');
  }
  return rows;
}

RunMark RunWriter::Mark() const {
  return {.run_id = run_id_,
          .settings = settings_,
          .episodes = {episodes_->rows, episodes_->checksum.Digest()},
          .learner = {learner_->rows, learner_->checksum.Digest()}};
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

absl::Status RunWriter::WriteBudgetSoFar(const BudgetReport& budget) {
  return WriteJsonFile(directory_.budget_so_far(), ToJson(budget));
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
