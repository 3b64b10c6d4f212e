// The recommendation's sentence from a table's rows and their statistics.
#include "sweepdir/recommendation.h"

#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

BudgetRow Row(int n_mcts, double mean, bool tied,
              const std::string& planning = kFixedPlanning) {
  BudgetRow row;
  row.planning = planning;
  row.n_mcts = n_mcts;
  row.runs = row.runs_with_final = 10;
  row.mean_final = mean;
  row.statistics.tied_with_best = tied;
  row.statistics.mean_interval = ConfidenceInterval{mean - 20, mean + 20};
  return row;
}

std::vector<BudgetRow> Curve() {
  std::vector<BudgetRow> rows = {Row(1, 20, false),   Row(4, 140, true),
                                 Row(8, 160, true),   Row(16, 150, true),
                                 Row(64, 110, false), Row(128, 100, false)};
  rows[2].best = true;
  return rows;
}

TEST(RecommendationTest, GivesTheTiedRangeTheBestAndTheWorse) {
  EXPECT_EQ(Recommendation(Curve()),
            "Recommendation: spend 4 to 16 traces per step; 8 is best "
            "(160.00, 95% interval 140.00 to 180.00), 1, 64 and 128 are "
            "worse at 95%.");
}

TEST(RecommendationTest, NamesWorseBudgetsInsideTheRange) {
  std::vector<BudgetRow> rows = Curve();
  rows[1].statistics.tied_with_best = false;  // 4
  rows[0].statistics.tied_with_best = true;   // 1
  EXPECT_THAT(Recommendation(rows),
              HasSubstr("spend 1 to 16 traces per step (except 4); 8 is "
                        "best"));
}

// Each combination of a sweep's extra axes is a sweep of its own.
TEST(RecommendationTest, OnePerCombinationOfTheExtraAxes) {
  std::vector<BudgetRow> rows;
  for (const char* rate : {"0.01", "0.1"}) {
    for (BudgetRow row : Curve()) {
      row.axes = {{"learning_rate", rate}};
      rows.push_back(row);
    }
  }
  const std::string one = Recommendation(Curve());
  EXPECT_EQ(Recommendation(rows), "`--learning_rate=0.01`: " + one +
                                      "\n\n`--learning_rate=0.1`: " + one);
}

TEST(RecommendationTest, AnAdaptiveRuleAimsAtAMean) {
  std::vector<BudgetRow> rows = {Row(8, 10, true, "gumbel"),
                                 Row(32, 12, true, "gumbel")};
  rows[1].best = true;
  EXPECT_THAT(Recommendation(rows),
              HasSubstr("with --planning=gumbel, aim at a mean of 8 to 32 "
                        "traces per step; 32 is best"));
  EXPECT_THAT(Recommendation(rows), HasSubstr("none is worse at 95%"));
}

TEST(RecommendationTest, SeveralRulesAreNamedByRuleAndNmcts) {
  std::vector<BudgetRow> rows = {Row(32, -53, false),
                                 Row(0, -47, true, "paper"),
                                 Row(32, -36, true, "gumbel")};
  rows[2].best = true;
  EXPECT_EQ(Recommendation(rows),
            "Recommendation: gumbel 32 is best (-36.00, 95% interval -56.00 "
            "to -16.00); paper own cannot be told apart from it at 95%; "
            "fixed 32 is worse at 95%.");
}

TEST(RecommendationTest, ABestApartFromEveryOtherRowSaysSo) {
  std::vector<BudgetRow> rows = {Row(4, -180, false),
                                 Row(4, -146, true, "gumbel")};
  rows[1].best = true;
  EXPECT_EQ(Recommendation(rows),
            "Recommendation: gumbel 4 is best (-146.00, 95% interval -166.00 "
            "to -126.00); every other row can be told apart from it at 95%; "
            "fixed 4 is worse at 95%.");
}

TEST(RecommendationTest, FewSeedsSayHowFarTheirIntervalsCover) {
  std::vector<BudgetRow> rows = Curve();
  rows[2].runs_with_final = 3;
  EXPECT_THAT(Recommendation(rows),
              HasSubstr("With 3 seeds a bootstrap interval covers at most "
                        "75%"));
  EXPECT_THAT(Recommendation(Curve()),
              ::testing::Not(HasSubstr("covers at most")));
  rows[2].runs_with_final = 1;
  EXPECT_THAT(Recommendation(rows),
              HasSubstr("With 1 seed there is no interval and nothing is "
                        "told apart: run more seeds."));
}

TEST(RecommendationTest, NoneWithoutAFinalPerformance) {
  BudgetRow row;
  row.n_mcts = 8;
  EXPECT_THAT(Recommendation({row}), HasSubstr("none"));
}

}  // namespace
}  // namespace ponder
