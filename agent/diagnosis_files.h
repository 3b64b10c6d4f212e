// What `ponder diagnose` writes (docs/planning.md, "Diagnosing a rule"):
//
//   diagnostics.csv  one row per real step (StepDiagnosis's fields, 0/1 for
//                    the flags), by episode and step
//   diagnostics.md   the summary table by episode-step bucket, which the
//                    command also prints: the CSV's name with .md for .csv
//
//   PONDER_ASSIGN_OR_RETURN(std::vector<std::string> files,
//                           WriteDiagnosisFiles(diagnosis, "runs/cp8/d.csv"));
#ifndef PONDER_AGENT_DIAGNOSIS_FILES_H_
#define PONDER_AGENT_DIAGNOSIS_FILES_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "agent/run_diagnosis.h"

namespace ponder {

// The columns of diagnostics.csv.
const std::vector<std::string>& DiagnosisColumns();

std::string DiagnosisCsv(const RunDiagnosis& diagnosis);

// Means over the steps of one bucket of episode steps.
struct DiagnosisBucket {
  std::string steps;  // "0", "1-4", "5-19", "20-99", "100+" or "all"
  int rows = 0;
  double traces = 0.0;
  double prior_entropy = 0.0;
  double target_entropy = 0.0;
  double reference_entropy = 0.0;
  double net_value_error = 0.0;     // |value_net - value_reference|
  double target_value_error = 0.0;  // |value_target - value_reference|
  double not_most_visited = 0.0;    // share of steps
  double prior_tv = 0.0;
  double target_tv = 0.0;
  double target_best_agrees = 0.0;  // share of steps
};

// The buckets that hold steps, in step order, then "all".
std::vector<DiagnosisBucket> SummarizeDiagnosis(const RunDiagnosis& diagnosis);

// A line saying what played and the summary as a Markdown table.
std::string DiagnosisSummary(const RunDiagnosis& diagnosis);

// The summary's file beside `csv_path`: its .csv replaced by .md (or .md
// appended).
std::string DiagnosisSummaryPath(const std::string& csv_path);

// Writes the CSV at `csv_path` (its folder made if missing) and the summary
// beside it; returns both paths. Errors name the file.
absl::StatusOr<std::vector<std::string>> WriteDiagnosisFiles(
    const RunDiagnosis& diagnosis, const std::string& csv_path);

}  // namespace ponder

#endif  // PONDER_AGENT_DIAGNOSIS_FILES_H_
