// Writes a run directory (docs/run_directory.md): the learner's only way to
// put a file there. JSON files are replaced atomically; the CSVs are
// appended and flushed row by row, so a killed run keeps what it recorded.
// No file is opened through a symbolic link, and every one lies in the run
// directory or its checkpoints folder, which must be real folders: a link
// planted in --out is replaced or refused, never followed.
//
// A row that cannot be written (a full disk) is kept and written, in order,
// with the next append or Flush(), so a disk that fills for a while pauses
// the records and loses none; the session decides when it has waited long
// enough (learner/run_checkpoints.h).
//
//   PONDER_ASSIGN_OR_RETURN(std::unique_ptr<RunWriter> writer,
//                           RunWriter::Create(dir, run_config));
//   writer->AppendEpisode(row);
//   PONDER_RETURN_IF_ERROR(writer->Flush());  // before a resume point
//   RunMark mark = writer->Mark();
//   PONDER_RETURN_IF_ERROR(writer->WriteSummary(summary));
#ifndef PONDER_RUNDIR_RUN_WRITER_H_
#define PONDER_RUNDIR_RUN_WRITER_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/checksum.h"
#include "common/json.h"
#include "common/sample.h"
#include "rundir/records.h"
#include "rundir/run_directory.h"
#include "settings/experiment_settings.h"

namespace ponder {

// How far a CSV had got: its rows and the checksum of its bytes up to the
// end of the last of them, header included.
struct CsvMark {
  int64_t rows = 0;
  uint64_t checksum = 0;
};

// What a resume point belongs to (learner/resume_point.h): the run (its id
// in config.json), every setting's text as config.json records it, and how
// far both CSVs had got.
struct RunMark {
  uint64_t run_id = 0;
  SettingTexts settings;
  CsvMark episodes;
  CsvMark learner;
};

class RunWriter {
 public:
  // Creates the run in `dir`, which may exist holding only what a launcher
  // and the run's lock put there first (logs/, learner.lock): a directory
  // holding a run (config.json) is refused with AlreadyExists (runs are
  // resumed, never overwritten), one holding anything else with
  // FailedPrecondition naming it. Writes config.json, with a new run id if
  // config.run_id is 0, and starts both CSVs with their headers.
  static absl::StatusOr<std::unique_ptr<RunWriter>> Create(
      const std::string& dir, const RunConfig& config);
  // Create's refusals, without writing anything: for a learner to check
  // before it puts its lock into `dir`.
  static absl::Status CheckNewRunDirectory(const std::string& dir);
  // Continues the run in `dir` from `mark`, a resume point's: keeps the rows
  // of both CSVs up to it and drops the rest. Refused (FailedPrecondition,
  // naming what differs) unless the mark is this run's: its run id that of
  // config.json, its settings those config.json records, and the CSVs'
  // first rows those it counted. Without a mark the run starts again: both
  // CSVs are begun anew.
  static absl::StatusOr<std::unique_ptr<RunWriter>> Reopen(
      const std::string& dir, const std::optional<RunMark>& mark);
  ~RunWriter();

  const RunDirectory& directory() const { return directory_; }

  void AppendEpisode(const EpisodeRow& row);
  void AppendLearner(const LearnerRow& row);
  // Writes the rows kept from appends that failed; Unavailable, naming the
  // file and the system's reason, while some remain unwritten.
  absl::Status Flush();
  // Rows appended but not yet written.
  int64_t unwritten_rows() const;
  // Where the run stands: its rows are all on disk once Flush() succeeded.
  RunMark Mark() const;

  // With its heartbeat: the time, this process's pid and host name in place
  // of whatever `progress` holds there.
  absl::Status WriteProgress(const RunProgress& progress);
  absl::Status WriteSummary(const RunSummary& summary);
  absl::Status WriteBudget(const BudgetReport& budget);
  // budget_so_far.json: the report as of now, with each progress.json.
  absl::Status WriteBudgetSoFar(const BudgetReport& budget);
  // The endpoint the learner bound (a "*" port resolved).
  absl::Status WriteEndpoint(const std::string& endpoint);
  // Replaces `path` with the observations of `states`, one per line under a
  // header o0,o1,...: the states the actors visited most recently (kept
  // beside each checkpoint for the policy-entropy figure).
  absl::Status WriteStates(const std::string& path,
                           const std::vector<const Sample*>& states);

  // One CSV, open for appending, and the bytes not yet written to it.
  struct Csv {
    std::string path;
    int fd = -1;
    std::string unwritten;
    int64_t rows = 0;              // appended, written or not
    StreamingChecksum64 checksum;  // of every byte appended
  };

 private:
  RunWriter(std::string dir, uint64_t run_id, SettingTexts settings,
            std::unique_ptr<Csv> episodes, std::unique_ptr<Csv> learner);

  RunDirectory directory_;
  uint64_t run_id_;
  SettingTexts settings_;
  std::unique_ptr<Csv> episodes_;
  std::unique_ptr<Csv> learner_;
  std::string host_;
};

}  // namespace ponder

#endif  // PONDER_RUNDIR_RUN_WRITER_H_
