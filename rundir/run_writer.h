// Writes a run directory (docs/run_directory.md): the learner's only way to
// put a file there. JSON files are replaced atomically; the CSVs are
// appended and flushed row by row, so a killed run keeps what it recorded.
//
//   PONDER_ASSIGN_OR_RETURN(std::unique_ptr<RunWriter> writer,
//                           RunWriter::Create(dir, run_config));
//   PONDER_RETURN_IF_ERROR(writer->AppendEpisode(row));
//   PONDER_RETURN_IF_ERROR(writer->WriteSummary(summary));
#ifndef PONDER_RUNDIR_RUN_WRITER_H_
#define PONDER_RUNDIR_RUN_WRITER_H_

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/json.h"
#include "common/sample.h"
#include "rundir/records.h"
#include "rundir/run_directory.h"

namespace ponder {

class RunWriter {
 public:
  // Creates `dir` and its checkpoints folder, writes config.json and starts
  // both CSVs with their headers. A `dir` that already holds a run
  // (config.json) is refused: runs are resumed (Reopen), never overwritten.
  static absl::StatusOr<std::unique_ptr<RunWriter>> Create(
      const std::string& dir, const RunConfig& config);
  // Continues the run in `dir` from a resume point: keeps the first
  // `episode_rows` rows of episodes.csv and `learner_rows` of learner.csv
  // (those recorded up to it), drops the rest and appends from there.
  static absl::StatusOr<std::unique_ptr<RunWriter>> Reopen(
      const std::string& dir, int64_t episode_rows, int64_t learner_rows);
  ~RunWriter();

  const RunDirectory& directory() const { return directory_; }

  absl::Status AppendEpisode(const EpisodeRow& row);
  absl::Status AppendLearner(const LearnerRow& row);
  // Rows in episodes.csv and learner.csv, for a resume point.
  int64_t episode_rows() const { return episode_rows_; }
  int64_t learner_rows() const { return learner_rows_; }
  // With its heartbeat: the time, this process's pid and host name in place
  // of whatever `progress` holds there.
  absl::Status WriteProgress(const RunProgress& progress);
  absl::Status WriteSummary(const RunSummary& summary);
  absl::Status WriteBudget(const BudgetReport& budget);
  // The endpoint the learner bound (a "*" port resolved).
  absl::Status WriteEndpoint(const std::string& endpoint);
  // Replaces `path` with the observations of `states`, one per line under a
  // header o0,o1,...: the states the actors visited most recently (kept
  // beside each checkpoint for the policy-entropy figure).
  absl::Status WriteStates(const std::string& path,
                           const std::vector<const Sample*>& states);

 private:
  RunWriter(std::string dir, FILE* episodes, FILE* learner,
            int64_t episode_rows = 0, int64_t learner_rows = 0)
      : directory_(std::move(dir)),
        episodes_(episodes),
        learner_(learner),
        episode_rows_(episode_rows),
        learner_rows_(learner_rows),
        host_(ThisHost()) {}
  absl::Status AppendLine(FILE* file, const std::string& line);

  RunDirectory directory_;
  FILE* episodes_;
  FILE* learner_;
  int64_t episode_rows_;
  int64_t learner_rows_;
  std::string host_;
};

}  // namespace ponder

#endif  // PONDER_RUNDIR_RUN_WRITER_H_
