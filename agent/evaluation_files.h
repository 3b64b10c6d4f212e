// The files `ponder eval` writes (docs/run_directory.md), in the run
// directory or its --out:
//
//   eval.csv        one row per episode: the settings that played it (on
//                   every row, so that evaluations concatenate), its
//                   episode number, reset seed, return, steps, whether the
//                   environment ended it and the traces it searched
//   eval_steps.csv  for an environment with diagnostics (RaceCar, Acrobot):
//                   one row per state, after the reset and after each step
//   eval_paths.png/.svg  RaceCar: the paths driven (experiment/figures.h)
//
//   PONDER_ASSIGN_OR_RETURN(std::vector<std::string> files,
//                           WriteEvaluationFiles(evaluation, "runs/cp8"));
//   PONDER_ASSIGN_OR_RETURN(std::vector<std::string> figures,
//                           DrawEvaluationPaths(evaluation, "runs/cp8"));
#ifndef PONDER_AGENT_EVALUATION_FILES_H_
#define PONDER_AGENT_EVALUATION_FILES_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "agent/run_evaluation.h"

namespace ponder {

// The columns of eval.csv.
const std::vector<std::string>& EvaluationColumns();

std::string EvaluationCsv(const RunEvaluation& evaluation);
// "episode,t" and the diagnostics' names; empty if the episodes have none.
std::string EvaluationStepsCsv(const RunEvaluation& evaluation);

// Writes the CSVs into `out_dir` (made if missing; an eval_steps.csv left
// by an earlier evaluation without diagnostics is removed). Returns the
// files written; errors name the file.
absl::StatusOr<std::vector<std::string>> WriteEvaluationFiles(
    const RunEvaluation& evaluation, const std::string& out_dir);

// For episodes that carry a car's pose (RaceCar), the figure of the paths
// from the CSVs in `out_dir`, its script's log in out_dir/logs; returns the
// figure files, none for other environments. FailedPrecondition if
// matplotlib is missing.
absl::StatusOr<std::vector<std::string>> DrawEvaluationPaths(
    const RunEvaluation& evaluation, const std::string& out_dir);

}  // namespace ponder

#endif  // PONDER_AGENT_EVALUATION_FILES_H_
