#include "experiment/sweep_report.h"

#include <cmath>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

RunRecord Record(int n_mcts, int seed, std::optional<double> final_value,
                 int episodes) {
  RunRecord record;
  record.run = {n_mcts, seed};
  record.summary.final_performance = final_value;
  record.summary.episodes = episodes;
  record.summary.real_steps = 10 * episodes;
  record.split[TimeCategory::kPlan] = episodes;
  record.split[TimeCategory::kOther] = episodes;
  return record;
}

TEST(MeanWithErrorTest, MatchesTheDefinition) {
  const std::vector<double> values = {1.0, 2.0, 6.0};
  MeanAndError stats = MeanWithError(values);
  const double mean = 3.0;
  double squares = 0;
  for (double v : values) squares += (v - mean) * (v - mean);
  EXPECT_DOUBLE_EQ(stats.mean, mean);
  ASSERT_TRUE(stats.standard_error.has_value());
  EXPECT_DOUBLE_EQ(*stats.standard_error, std::sqrt(squares / 2 / 3));
  EXPECT_FALSE(MeanWithError({4.0}).standard_error.has_value());
}

TEST(AggregateByBudgetTest, GroupsByNmctsAndMarksTheBest) {
  std::vector<RunRecord> runs = {
      Record(1, 1, 10.0, 100), Record(1, 2, 20.0, 300), Record(8, 1, 50.0, 40),
      Record(8, 2, std::nullopt, 20), Record(64, 1, 30.0, 4)};
  std::vector<BudgetRow> rows = AggregateByBudget(runs);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].n_mcts, 1);
  EXPECT_DOUBLE_EQ(*rows[0].mean_final, 15.0);
  EXPECT_DOUBLE_EQ(rows[0].mean_episodes, 200.0);
  EXPECT_DOUBLE_EQ(rows[0].mean_real_steps, 2000.0);
  EXPECT_DOUBLE_EQ(rows[0].mean_split[TimeCategory::kPlan], 200.0);
  // A run without episodes in the final window is left out of the mean.
  EXPECT_EQ(rows[1].runs, 2);
  EXPECT_EQ(rows[1].runs_with_final, 1);
  EXPECT_DOUBLE_EQ(*rows[1].mean_final, 50.0);
  EXPECT_FALSE(rows[1].standard_error.has_value());
  EXPECT_FALSE(rows[0].best);
  EXPECT_TRUE(rows[1].best);
  EXPECT_FALSE(rows[2].best);
}

}  // namespace
}  // namespace ponder
