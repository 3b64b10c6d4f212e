// Reads back what a learner left in a run directory (docs/run_directory.md),
// for `ponder run`'s closing summary, the sweep's tables, the figures and
// tests. Errors name the file (and the key or line).
//
//   PONDER_ASSIGN_OR_RETURN(RunSummary summary, ReadRunSummary(run_dir));
//   if (summary.finished) ...
//   PONDER_ASSIGN_OR_RETURN(BudgetReport budget, ReadBudgetReport(run_dir));
//   PONDER_ASSIGN_OR_RETURN(ExperimentConfig ran, ReadRunConfig(run_dir));
#ifndef PONDER_RUNDIR_RUN_READER_H_
#define PONDER_RUNDIR_RUN_READER_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/experiment_config.h"
#include "rundir/records.h"

namespace ponder {

// NotFound if the run never wrote the file (summary.json: it did not end).
absl::StatusOr<RunSummary> ReadRunSummary(const std::string& run_dir);
absl::StatusOr<RunProgress> ReadRunProgress(const std::string& run_dir);
absl::StatusOr<BudgetReport> ReadBudgetReport(const std::string& run_dir);
absl::StatusOr<std::vector<EpisodeRow>> ReadEpisodes(
    const std::string& run_dir);
absl::StatusOr<std::vector<LearnerRow>> ReadLearnerRows(
    const std::string& run_dir);
// config.json's "settings": the configuration the run had, as in force
// (SettingsFromJson, common/experiment_settings.h).
absl::StatusOr<ExperimentConfig> ReadRunConfig(const std::string& run_dir);
// The endpoint the learner published, without the newline.
absl::StatusOr<std::string> ReadEndpoint(const std::string& run_dir);

// Whether `run_dir` holds a summary.json that says the run finished.
bool RunFinished(const std::string& run_dir);

}  // namespace ponder

#endif  // PONDER_RUNDIR_RUN_READER_H_
