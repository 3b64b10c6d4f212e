// `ponder tune`'s decisions on made-up results: where it refines, whom it
// races, when it stops, and that it decides the same from the same runs.
#include "experiment/tuner.h"

#include <cmath>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;
using Performance = std::function<double(int n_mcts, int seed)>;

// A peak at 12 traces, falling by 40 per doubling squared, with a seed
// effect shared by every budget and a little noise of its own.
double Peaked(int n_mcts, int seed) {
  const double octaves = std::log2(n_mcts / 12.0);
  return 150.0 - 40.0 * octaves * octaves + 10.0 * std::sin(seed) +
         3.0 * std::sin(7.0 * seed + n_mcts);
}

std::vector<RunRecord> Finished(const Tuner& tuner, const Performance& f) {
  std::vector<RunRecord> records;
  for (const SweepRun& run : tuner.Runs()) {
    RunRecord record;
    record.run = run;
    record.summary.final_performance = f(run.n_mcts, run.seed);
    records.push_back(record);
  }
  return records;
}

// Advances until the tuner stops; the runs it asked for, round by round.
std::vector<std::vector<SweepRun>> TuneToEnd(Tuner& tuner,
                                             const Performance& f) {
  std::vector<std::vector<SweepRun>> rounds = {tuner.Runs()};
  while (tuner.Advance(Finished(tuner, f))) rounds.push_back(tuner.Runs());
  return rounds;
}

int SeedsOf(const Tuner& tuner, int n_mcts) {
  int seeds = 0;
  for (const SweepRun& run : tuner.Runs()) seeds += run.n_mcts == n_mcts;
  return seeds;
}

const BudgetRow* Best(const Tuner& tuner) {
  for (const BudgetRow& row : tuner.Rows()) {
    if (row.best) return &row;
  }
  return nullptr;
}

TEST(NiceMidpointTest, HalfwayInLogOnTheOneTwoThreeGrid) {
  EXPECT_EQ(NiceMidpoint(8, 16), 12);
  EXPECT_EQ(NiceMidpoint(4, 16), 8);
  EXPECT_EQ(NiceMidpoint(64, 256), 128);
  EXPECT_EQ(NiceMidpoint(2, 4), 3);
  EXPECT_EQ(NiceMidpoint(4, 8), 6);
  EXPECT_EQ(NiceMidpoint(16, 32), 24);
  EXPECT_FALSE(NiceMidpoint(1, 2).has_value());
  EXPECT_FALSE(NiceMidpoint(4, 6).has_value());
  EXPECT_FALSE(NiceMidpoint(12, 16).has_value());
}

TEST(TunerTest, FindsThePeakRacingOnlyWhatIsStillTied) {
  absl::StatusOr<Tuner> tuner = Tuner::Make({});
  ASSERT_TRUE(tuner.ok()) << tuner.status();
  EXPECT_EQ(tuner->Runs().size(), 25u);  // 1, 4, 16, 64, 256 x 5 seeds
  TuneToEnd(*tuner, Peaked);
  ASSERT_NE(Best(*tuner), nullptr);
  EXPECT_EQ(Best(*tuner)->n_mcts, 12);
  // Refined down to the finest grid beside the peak.
  const std::vector<int> grid = tuner->Grid();
  for (int n : {8, 12, 16}) {
    EXPECT_NE(std::find(grid.begin(), grid.end(), n), grid.end()) << n;
  }
  // Far budgets kept their first seeds; the peak got the most.
  EXPECT_EQ(SeedsOf(*tuner, 1), 5);
  EXPECT_EQ(SeedsOf(*tuner, 256), 5);
  EXPECT_EQ(SeedsOf(*tuner, 12), 10);
  EXPECT_LE(tuner->Runs().size(), 80u);
  EXPECT_LT(tuner->Runs().size(), 12u * 10u);  // the full grid's runs
  EXPECT_THAT(tuner->StopReason(), HasSubstr("Stopped"));
  EXPECT_GE(tuner->Rounds().size(), 2u);
}

// A rerun (or a resumed tune) sees the same finished runs and so asks for
// the same runs in every round.
TEST(TunerTest, DecidesTheSameFromTheSameRuns) {
  absl::StatusOr<Tuner> first = Tuner::Make({});
  absl::StatusOr<Tuner> second = Tuner::Make({});
  ASSERT_TRUE(first.ok() && second.ok());
  const auto first_rounds = TuneToEnd(*first, Peaked);
  const auto second_rounds = TuneToEnd(*second, Peaked);
  ASSERT_EQ(first_rounds.size(), second_rounds.size());
  for (size_t i = 0; i < first_rounds.size(); ++i) {
    ASSERT_EQ(first_rounds[i].size(), second_rounds[i].size()) << i;
    for (size_t j = 0; j < first_rounds[i].size(); ++j) {
      EXPECT_EQ(first_rounds[i][j].Name(), second_rounds[i][j].Name());
    }
  }
  EXPECT_EQ(first->Rounds(), second->Rounds());
}

TEST(TunerTest, AFlatCurveStopsAtMaxSeedsWithEveryBudgetTied) {
  absl::StatusOr<Tuner> tuner = Tuner::Make(
      {.coarse_grid = {2, 8, 32}, .first_seeds = 3, .max_seeds = 6});
  ASSERT_TRUE(tuner.ok());
  TuneToEnd(*tuner, [](int n, int seed) {
    return 100.0 + 20.0 * std::sin(3.0 * seed + n);
  });
  EXPECT_THAT(tuner->StopReason(), HasSubstr("cannot be told apart"));
  for (int n : tuner->Grid()) EXPECT_LE(SeedsOf(*tuner, n), 6) << n;
}

TEST(TunerTest, TheRunCapCutsTheRoundsShort) {
  absl::StatusOr<Tuner> tuner = Tuner::Make({.max_runs = 12});
  ASSERT_TRUE(tuner.ok());
  // Round 1 cut to 12: 1 and 4 with five seeds, 16 with two.
  EXPECT_EQ(tuner->Runs().size(), 12u);
  EXPECT_EQ(SeedsOf(*tuner, 16), 2);
  EXPECT_FALSE(tuner->Advance(Finished(*tuner, Peaked)));
  EXPECT_THAT(tuner->StopReason(), HasSubstr("cap of 12 runs"));
}

TEST(TunerTest, ABestAtTheGridsEdgeExtendsIt) {
  absl::StatusOr<Tuner> tuner = Tuner::Make({.coarse_grid = {1, 4, 16}});
  ASSERT_TRUE(tuner.ok());
  ASSERT_TRUE(tuner->Advance(
      Finished(*tuner, [](int n, int seed) { return n + 0.1 * seed; })));
  const std::vector<int> grid = tuner->Grid();
  EXPECT_NE(std::find(grid.begin(), grid.end(), 64), grid.end());
  EXPECT_NE(std::find(grid.begin(), grid.end(), 8), grid.end());
}

// Between two budgets both tied with the best the optimum may lie anywhere.
TEST(TunerTest, APlateauIsRefinedWhereverItIsTied) {
  absl::StatusOr<Tuner> tuner = Tuner::Make({.coarse_grid = {1, 4, 16, 64}});
  ASSERT_TRUE(tuner.ok());
  ASSERT_TRUE(tuner->Advance(Finished(*tuner, [](int n, int seed) {
    return n == 1 ? 0.0 : 100.0 + (n == 4 ? 3.0 : 0.0) + 5 * std::sin(seed * n);
  })));
  ASSERT_EQ(Best(*tuner)->n_mcts, 4);
  const std::vector<int> grid = tuner->Grid();
  EXPECT_EQ(grid, (std::vector<int>{1, 2, 4, 8, 16, 32, 64}));
  EXPECT_EQ(SeedsOf(*tuner, 1), 5);    // worse: no more seeds
  EXPECT_EQ(SeedsOf(*tuner, 64), 10);  // tied: raced on
}

TEST(TunerTest, RunsOfOtherRulesAndSeedsAreIgnored) {
  absl::StatusOr<Tuner> tuner =
      Tuner::Make({.planning = "kl", .coarse_grid = {4, 16}});
  ASSERT_TRUE(tuner.ok());
  EXPECT_EQ(tuner->Runs().front().Name(), "kl-n4-s1");
  std::vector<RunRecord> records = Finished(*tuner, Peaked);
  RunRecord fixed = records.front();
  fixed.run.planning = kFixedPlanning;
  fixed.summary.final_performance = 1e9;
  records.push_back(fixed);
  RunRecord later_seed = records.front();
  later_seed.run.seed = 99;
  later_seed.summary.final_performance = 1e9;
  records.push_back(later_seed);
  tuner->Advance(records);
  for (const BudgetRow& row : tuner->Rows()) {
    EXPECT_EQ(row.planning, "kl");
    EXPECT_EQ(row.runs, 5);
  }
}

TEST(TunerTest, RefusesWhatItCannotTune) {
  EXPECT_THAT(Tuner::Make({.planning = "paper"}).status().message(),
              HasSubstr("sets its own traces"));
  EXPECT_THAT(Tuner::Make({.planning = "nonesuch"}).status().message(),
              HasSubstr("no such rule"));
  EXPECT_THAT(Tuner::Make({.first_seeds = 1}).status().message(),
              HasSubstr("--first_seeds"));
  EXPECT_THAT(
      Tuner::Make({.first_seeds = 6, .max_seeds = 4}).status().message(),
      HasSubstr("--max_seeds"));
  EXPECT_THAT(Tuner::Make({.coarse_grid = {8, 4}}).status().message(),
              HasSubstr("--n_mcts"));
  EXPECT_THAT(Tuner::Make({.max_runs = 0}).status().message(),
              HasSubstr("--max_runs"));
}

}  // namespace
}  // namespace ponder
