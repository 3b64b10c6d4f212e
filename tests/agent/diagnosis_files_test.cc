// `ponder diagnose`'s summary: the buckets of episode steps that occur, in
// step order, then all, each the mean of its steps.
#include "agent/diagnosis_files.h"

#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

StepDiagnosis Step(int step, double value_net, bool most_visited) {
  return {.step = step,
          .traces = 8,
          .value_net = value_net,
          .value_reference = 10.0,
          .action_is_most_visited = most_visited,
          .target_best_agrees = true};
}

TEST(DiagnosisSummaryTest, BucketsThatOccurInStepOrderThenAll) {
  RunDiagnosis diagnosis;
  diagnosis.steps = {Step(0, 12.0, true), Step(3, 7.0, false),
                     Step(4, 10.0, true), Step(150, 14.0, false)};
  const std::vector<DiagnosisBucket> buckets = SummarizeDiagnosis(diagnosis);
  std::vector<std::string> names;
  for (const DiagnosisBucket& bucket : buckets) names.push_back(bucket.steps);
  EXPECT_EQ(names, (std::vector<std::string>{"0", "1-4", "100+", "all"}));

  EXPECT_EQ(buckets[1].rows, 2);
  EXPECT_DOUBLE_EQ(buckets[1].net_value_error, 1.5);  // (3 + 0) / 2
  EXPECT_DOUBLE_EQ(buckets[1].not_most_visited, 0.5);
  const DiagnosisBucket& all = buckets.back();
  EXPECT_EQ(all.rows, 4);
  EXPECT_DOUBLE_EQ(all.traces, 8.0);
  EXPECT_DOUBLE_EQ(all.net_value_error, 2.25);  // (2 + 3 + 0 + 4) / 4
  EXPECT_DOUBLE_EQ(all.not_most_visited, 0.5);
  EXPECT_DOUBLE_EQ(all.target_best_agrees, 1.0);
  EXPECT_THAT(DiagnosisSummary(diagnosis), HasSubstr("| 100+ | 1 | 8.0 |"));
}

TEST(DiagnosisSummaryTest, SummaryFileIsBesideTheCsv) {
  EXPECT_EQ(DiagnosisSummaryPath("runs/cp8/diagnostics.csv"),
            "runs/cp8/diagnostics.md");
  EXPECT_EQ(DiagnosisSummaryPath("d.txt"), "d.txt.md");
}

}  // namespace
}  // namespace ponder
