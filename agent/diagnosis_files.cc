#include "agent/diagnosis_files.h"

#include <cmath>
#include <filesystem>
#include <system_error>

#include "absl/status/status.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "common/file_util.h"
#include "common/shortest_decimal.h"
#include "common/status_macros.h"

namespace ponder {
namespace {

// The buckets' first steps; each runs to the next one's.
constexpr int kBucketStarts[] = {0, 1, 5, 20, 100};
constexpr int kBuckets = sizeof(kBucketStarts) / sizeof(kBucketStarts[0]);

int BucketOf(int step) {
  int bucket = 0;
  while (bucket + 1 < kBuckets && step >= kBucketStarts[bucket + 1]) ++bucket;
  return bucket;
}

std::string BucketName(int bucket) {
  const int first = kBucketStarts[bucket];
  if (bucket + 1 == kBuckets) return absl::StrCat(first, "+");
  const int last = kBucketStarts[bucket + 1] - 1;
  return first == last ? absl::StrCat(first) : absl::StrCat(first, "-", last);
}

void Add(const StepDiagnosis& step, DiagnosisBucket* bucket) {
  ++bucket->rows;
  bucket->traces += step.traces;
  bucket->prior_entropy += step.prior_entropy;
  bucket->target_entropy += step.target_entropy;
  bucket->reference_entropy += step.reference_entropy;
  bucket->net_value_error += std::abs(step.value_net - step.value_reference);
  bucket->target_value_error +=
      std::abs(step.value_target - step.value_reference);
  bucket->not_most_visited += step.action_is_most_visited ? 0.0 : 1.0;
  bucket->prior_tv += step.prior_tv;
  bucket->target_tv += step.target_tv;
  bucket->target_best_agrees += step.target_best_agrees ? 1.0 : 0.0;
}

void TakeMeans(DiagnosisBucket* bucket) {
  const double n = bucket->rows;
  for (double* sum :
       {&bucket->traces, &bucket->prior_entropy, &bucket->target_entropy,
        &bucket->reference_entropy, &bucket->net_value_error,
        &bucket->target_value_error, &bucket->not_most_visited,
        &bucket->prior_tv, &bucket->target_tv, &bucket->target_best_agrees}) {
    *sum /= n;
  }
}

}  // namespace

const std::vector<std::string>& DiagnosisColumns() {
  static const std::vector<std::string> columns = {
      "episode",         "step",
      "traces",          "policy_weight",
      "value_weight",    "prior_entropy",
      "target_entropy",  "reference_entropy",
      "value_net",       "value_target",
      "value_reference", "action",
      "most_visited",    "action_is_most_visited",
      "reference_best",  "target_best_agrees",
      "target_tv",       "prior_tv"};
  return columns;
}

std::string DiagnosisCsv(const RunDiagnosis& diagnosis) {
  std::string csv = absl::StrCat(absl::StrJoin(DiagnosisColumns(), ","), "\n");
  for (const StepDiagnosis& s : diagnosis.steps) {
    absl::StrAppend(
        &csv, s.episode, ",", s.step, ",", s.traces, ",",
        ShortestDecimal(s.policy_weight), ",", ShortestDecimal(s.value_weight),
        ",", ShortestDecimal(s.prior_entropy), ",",
        ShortestDecimal(s.target_entropy), ",",
        ShortestDecimal(s.reference_entropy), ",", ShortestDecimal(s.value_net),
        ",", ShortestDecimal(s.value_target), ",",
        ShortestDecimal(s.value_reference), ",");
    absl::StrAppend(&csv, s.action, ",", s.most_visited, ",",
                    s.action_is_most_visited ? 1 : 0, ",", s.reference_best,
                    ",", s.target_best_agrees ? 1 : 0, ",",
                    ShortestDecimal(s.target_tv), ",",
                    ShortestDecimal(s.prior_tv), "\n");
  }
  return csv;
}

std::vector<DiagnosisBucket> SummarizeDiagnosis(const RunDiagnosis& diagnosis) {
  std::vector<DiagnosisBucket> buckets(kBuckets);
  DiagnosisBucket all{.steps = "all"};
  for (const StepDiagnosis& step : diagnosis.steps) {
    Add(step, &buckets[BucketOf(step.step)]);
    Add(step, &all);
  }
  std::vector<DiagnosisBucket> summary;
  for (int b = 0; b < kBuckets; ++b) {
    if (buckets[b].rows == 0) continue;
    buckets[b].steps = BucketName(b);
    TakeMeans(&buckets[b]);
    summary.push_back(buckets[b]);
  }
  if (all.rows > 0) {
    TakeMeans(&all);
    summary.push_back(all);
  }
  return summary;
}

std::string DiagnosisSummary(const RunDiagnosis& diagnosis) {
  const EvaluationSettings& s = diagnosis.settings;
  std::string text = absl::StrFormat(
      "%s, %s network, n_mcts=%d (%s, actions %s, c=%g): %d episodes, %d "
      "steps, each against a fresh %d-trace search\n\n",
      s.env, s.checkpoint, s.n_mcts, s.planning, s.actions, s.exploration_c,
      diagnosis.episodes, diagnosis.steps.size(), diagnosis.reference_traces);
  absl::StrAppend(
      &text,
      "| steps | rows | traces | entropy prior -> target (ref) | "
      "value error net -> target | not most visited | TV prior -> target | "
      "target argmax = ref |\n",
      "|---|---:|---:|---|---|---:|---|---:|\n");
  for (const DiagnosisBucket& b : SummarizeDiagnosis(diagnosis)) {
    absl::StrAppend(
        &text, absl::StrFormat(
                   "| %s | %d | %.1f | %.3f -> %.3f (%.3f) | %.3g -> %.3g "
                   "| %.1f%% | %.3f -> %.3f | %.1f%% |\n",
                   b.steps, b.rows, b.traces, b.prior_entropy, b.target_entropy,
                   b.reference_entropy, b.net_value_error, b.target_value_error,
                   100.0 * b.not_most_visited, b.prior_tv, b.target_tv,
                   100.0 * b.target_best_agrees));
  }
  return text;
}

std::string DiagnosisSummaryPath(const std::string& csv_path) {
  if (absl::EndsWith(csv_path, ".csv")) {
    return absl::StrCat(csv_path.substr(0, csv_path.size() - 4), ".md");
  }
  return absl::StrCat(csv_path, ".md");
}

absl::StatusOr<std::vector<std::string>> WriteDiagnosisFiles(
    const RunDiagnosis& diagnosis, const std::string& csv_path) {
  const std::filesystem::path folder =
      std::filesystem::path(csv_path).parent_path();
  if (!folder.empty()) {
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error) {
      return absl::InternalError(absl::StrCat("cannot create ", folder.string(),
                                              ": ", error.message()));
    }
  }
  const std::string summary_path = DiagnosisSummaryPath(csv_path);
  PONDER_RETURN_IF_ERROR(
      WriteFileAtomically(csv_path, DiagnosisCsv(diagnosis)));
  PONDER_RETURN_IF_ERROR(
      WriteFileAtomically(summary_path, DiagnosisSummary(diagnosis)));
  return std::vector<std::string>{csv_path, summary_path};
}

}  // namespace ponder
