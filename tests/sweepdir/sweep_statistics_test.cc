// The paired bootstrap: deterministic intervals, their width against the t
// interval they imitate, and what pairing by seed buys.
#include "sweepdir/sweep_statistics.h"

#include <cmath>
#include <vector>

#include "gtest/gtest.h"

namespace ponder {
namespace {

// Deterministic values with a spread, for intervals that must not depend
// on where they came from.
std::vector<double> Spread(int n, double centre, double width) {
  std::vector<double> values;
  for (int i = 0; i < n; ++i) {
    // A fixed, irregular order of offsets in [-width, width].
    values.push_back(centre + width * std::sin(1.7 * i + 0.3));
  }
  return values;
}

double MeanOf(const std::vector<double>& values) {
  double sum = 0;
  for (double value : values) sum += value;
  return sum / values.size();
}

double StandardErrorOf(const std::vector<double>& values) {
  const double mean = MeanOf(values);
  double squares = 0;
  for (double value : values) squares += (value - mean) * (value - mean);
  return std::sqrt(squares / (values.size() - 1) / values.size());
}

TEST(StudentT975Test, MatchesTheQuantilesTabulatedAndBeyond) {
  EXPECT_NEAR(StudentT975(1), 12.7062, 1e-4);
  EXPECT_NEAR(StudentT975(9), 2.26216, 1e-5);
  EXPECT_NEAR(StudentT975(30), 2.04227, 1e-5);
  // scipy.stats.t.ppf(0.975, df)
  EXPECT_NEAR(StudentT975(31), 2.0395134, 5e-6);
  EXPECT_NEAR(StudentT975(120), 1.9799304, 1e-6);
}

TEST(BootstrapMeanIntervalTest, IsTheSameOnEveryCall) {
  const std::vector<double> values = Spread(7, 100.0, 30.0);
  const auto first = BootstrapMeanInterval(values);
  const auto second = BootstrapMeanInterval(values);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->low, second->low);
  EXPECT_EQ(first->high, second->high);
  EXPECT_TRUE(first->Contains(MeanOf(values)));
}

TEST(BootstrapMeanIntervalTest, NeedsTwoValues) {
  EXPECT_FALSE(BootstrapMeanInterval({}).has_value());
  EXPECT_FALSE(BootstrapMeanInterval({3.0}).has_value());
}

// With three seeds the expanded tail is 7e-8: the interval is the range.
TEST(BootstrapMeanIntervalTest, WithThreeSeedsIsTheirRange) {
  const auto interval = BootstrapMeanInterval({10.0, 40.0, 25.0});
  ASSERT_TRUE(interval.has_value());
  EXPECT_DOUBLE_EQ(interval->low, 10.0);
  EXPECT_DOUBLE_EQ(interval->high, 40.0);
}

// Expanded, the percentile interval is about as wide as the t interval;
// plain 2.5% percentiles would be 18% narrower at 10 seeds, 9% at 20.
TEST(BootstrapMeanIntervalTest, IsAboutAsWideAsTheTInterval) {
  for (int n : {10, 20, 40}) {
    const std::vector<double> values = Spread(n, 50.0, 20.0);
    const auto interval = BootstrapMeanInterval(values);
    ASSERT_TRUE(interval.has_value());
    const double t_width = 2 * StudentT975(n - 1) * StandardErrorOf(values);
    const double ratio = (interval->high - interval->low) / t_width;
    EXPECT_GT(ratio, 0.95) << n;
    EXPECT_LT(ratio, 1.05) << n;
  }
}

// Seeds that move every budget alike: the paired difference sees a steady
// 10 below the best, the unpaired one only noise.
TEST(CompareWithBestTest, PairingBySeedRemovesTheSharedSpread) {
  SeedValues best;
  SeedValues other;
  for (int seed = 1; seed <= 8; ++seed) {
    best[seed] = 100.0 * seed;
    other[seed] = 100.0 * seed - 10.0 + (seed % 2 == 0 ? 1.0 : -1.0);
  }
  const std::vector<BudgetStatistics> stats = CompareWithBest({other, best}, 1);
  ASSERT_EQ(stats.size(), 2u);
  EXPECT_EQ(stats[0].paired_seeds, 8);
  EXPECT_DOUBLE_EQ(*stats[0].difference_to_best, -10.0);
  ASSERT_TRUE(stats[0].difference_interval.has_value());
  EXPECT_LT(stats[0].difference_interval->high, 0.0);
  EXPECT_FALSE(stats[0].tied_with_best);

  std::vector<double> best_values, other_values;
  for (const auto& [seed, value] : best) best_values.push_back(value);
  for (const auto& [seed, value] : other) other_values.push_back(value);
  const auto unpaired = BootstrapDifferenceInterval(other_values, best_values);
  ASSERT_TRUE(unpaired.has_value());
  EXPECT_TRUE(unpaired->Contains(0.0));

  EXPECT_DOUBLE_EQ(*stats[1].difference_to_best, 0.0);
  EXPECT_TRUE(stats[1].tied_with_best);
  EXPECT_FALSE(stats[1].difference_interval.has_value());
}

TEST(CompareWithBestTest, PairsOnlyTheSeedsBothRan) {
  const SeedValues best = {{1, 50.0}, {2, 60.0}, {3, 70.0}, {4, 80.0}};
  const SeedValues fewer = {{1, 40.0}, {2, 45.0}, {9, 500.0}};
  const std::vector<BudgetStatistics> stats = CompareWithBest({best, fewer}, 0);
  EXPECT_EQ(stats[1].paired_seeds, 2);
  EXPECT_DOUBLE_EQ(*stats[1].difference_to_best, -12.5);  // seeds 1 and 2
}

TEST(CompareWithBestTest, FallsBackToUnpairedWithoutSharedSeeds) {
  const SeedValues best = {{1, 50.0}, {2, 60.0}, {3, 70.0}};
  const SeedValues apart = {{11, 1.0}, {12, 2.0}, {13, 3.0}};
  const SeedValues single = {{1, 55.0}};
  const std::vector<BudgetStatistics> stats =
      CompareWithBest({best, apart, single}, 0);
  EXPECT_EQ(stats[1].paired_seeds, 0);
  EXPECT_DOUBLE_EQ(*stats[1].difference_to_best, -58.0);
  ASSERT_TRUE(stats[1].difference_interval.has_value());
  EXPECT_FALSE(stats[1].tied_with_best);
  // One value: a difference, but no interval to tell it apart.
  EXPECT_DOUBLE_EQ(*stats[2].difference_to_best, -5.0);
  EXPECT_FALSE(stats[2].difference_interval.has_value());
  EXPECT_FALSE(stats[2].mean_interval.has_value());
  EXPECT_TRUE(stats[2].tied_with_best);
}

}  // namespace
}  // namespace ponder
