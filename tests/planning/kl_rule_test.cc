// The KL stopper: its stopping points on scripted visits, its pacing, and
// the mean it reaches in a real search.
#include "planning/kl_rule.h"

#include <cmath>
#include <vector>

#include "gtest/gtest.h"
#include "mcts/mcts.h"
#include "net/evaluator.h"
#include "planning/mcts_root_search.h"
#include "tests/planning/scripted_search.h"
#include "tests/testing/toy_mdp.h"

namespace ponder {
namespace {

PlanningOptions KlOptions(double threshold = 1e-3) {
  PlanningOptions options;
  options.rule = "kl";
  options.kl_threshold = threshold;
  options.kl_pace = 0.1;
  options.kl_bank = 2.0;
  return options;
}

std::vector<ScriptedTrace> Alternating() {
  std::vector<ScriptedTrace> script;
  for (int i = 0; i < 100; ++i) script.push_back({i % 2, 0.0});
  return script;
}

TEST(VisitKl, IsZeroForTheSameDistributionAndPositiveOtherwise) {
  EXPECT_EQ(VisitKl(std::vector<double>{1, 2}, std::vector<double>{2, 4}), 0);
  EXPECT_NEAR(VisitKl(std::vector<double>{1, 0}, std::vector<double>{2, 1}),
              std::log(1.5), 1e-12);
  EXPECT_EQ(VisitKl(std::vector<double>{0, 0}, std::vector<double>{1, 1}), 0);
}

TEST(KlRule, StopsAfterTheMinimumWhenTheVisitsDoNotMove) {
  KlRule rule(16, KlOptions());
  ScriptedSearch search(2, {{0, 0.0}});
  ASSERT_TRUE(rule.PlanStep({}, &search).ok());
  EXPECT_EQ(search.runs(), (std::vector<int>{1, 2}));
  EXPECT_EQ(search.traces(), 3);  // |A| + 1
}

TEST(KlRule, StopsWhereTheKlPerTraceFallsBelowTheThreshold) {
  // Visits (1,0) -> (2,1): KL/2 = 0.20; -> (3,2): 0.0047; -> (4,3): 0.00084,
  // below 1e-3.
  KlRule rule(16, KlOptions(1e-3));
  ScriptedSearch search(2, Alternating());
  ASSERT_TRUE(rule.PlanStep({}, &search).ok());
  EXPECT_EQ(search.traces(), 7);
  // A threshold of 1e-4 needs more: (5,4) 2.6e-4, (6,5) 1.03e-4,
  // (7,6) 4.9e-5.
  KlRule strict(16, KlOptions(1e-4));
  ScriptedSearch longer(2, Alternating());
  ASSERT_TRUE(strict.PlanStep({}, &longer).ok());
  EXPECT_EQ(longer.traces(), 13);
}

TEST(KlRule, PacesTheThresholdAndBanksTheSavedTraces) {
  KlRule rule(16, KlOptions());
  ScriptedSearch search(2, {{0, 0.0}});
  ASSERT_TRUE(rule.PlanStep({}, &search).ok());  // 3 traces, 13 saved
  EXPECT_DOUBLE_EQ(rule.State()[0], std::log(1e-3) + 0.1 * (3.0 - 16.0) / 16);
  EXPECT_EQ(rule.State()[1], 13.0);
  // The next step may spend 16 + 13; a search that never settles does.
  KlRule tiny(16, KlOptions(1e-300));
  ASSERT_TRUE(tiny.Restore({KlRule::kMinLogThreshold, 13.0}).ok());
  ScriptedSearch busy(3, Alternating());
  ASSERT_TRUE(tiny.PlanStep({}, &busy).ok());
  EXPECT_EQ(busy.traces(), 29);
  EXPECT_EQ(tiny.State()[1], 0.0);
  // Savings beyond 2 * n_mcts are lost: the bank is capped.
  KlRule capped(16, KlOptions());
  for (int step = 0; step < 5; ++step) {
    ScriptedSearch still(2, {{0, 0.0}});
    ASSERT_TRUE(capped.PlanStep({}, &still).ok());
  }
  EXPECT_EQ(capped.State()[1], 32.0);
}

TEST(KlRule, NeverRunsMoreThanItsAllowance) {
  KlRule rule(8, KlOptions(1e-300));
  ASSERT_TRUE(rule.Restore({KlRule::kMinLogThreshold, 0.0}).ok());
  ScriptedSearch search(3, Alternating());
  ASSERT_TRUE(rule.PlanStep({}, &search).ok());
  EXPECT_EQ(search.runs(), (std::vector<int>{1, 3, 3, 1}));
}

TEST(KlRule, AStoppedStepLeavesTheStateAlone) {
  KlRule rule(16, KlOptions());
  const std::vector<double> before = rule.State();
  ScriptedSearch search(2, Alternating(), 0, /*stop_after=*/4);
  ASSERT_TRUE(rule.PlanStep({}, &search).ok());
  EXPECT_TRUE(search.stopped());
  EXPECT_EQ(rule.State(), before);
}

TEST(KlRule, RefusesAForeignState) {
  KlRule rule(16, KlOptions());
  EXPECT_FALSE(rule.Restore({}).ok());
  EXPECT_FALSE(rule.Restore({1.0, 0.0}).ok());    // threshold above 1
  EXPECT_FALSE(rule.Restore({-1.0, 33.0}).ok());  // bank above its cap
  EXPECT_FALSE(rule.Restore({std::nan(""), 0.0}).ok());
  EXPECT_TRUE(rule.Restore({-1.0, 32.0}).ok());
}

// In a real search over many episodes of a toy task the realised mean
// settles at n_mcts: within 5% over the last 3000 of 4000 steps.
TEST(KlRule, RealisedMeanConvergesToNBar) {
  for (int n_mcts : {8, 20}) {
    SCOPED_TRACE(n_mcts);
    ToyMdp mdp = ChainMdp(6);
    UniformEvaluator evaluator(1, mdp.num_actions());
    Mcts mcts(MctsOptions(), &mdp, &evaluator, /*seed=*/3);
    KlRule rule(n_mcts, KlOptions());
    auto never = [] { return false; };
    int64_t late_traces = 0, late_steps = 0;
    int steps = 0;
    int min_traces = 1 << 30, max_traces = 0;
    while (steps < 4000) {
      mdp.Reset(0);
      ASSERT_TRUE(mcts.StartEpisode(mdp.Save()).ok());
      for (int t = 0; t < 30 && steps < 4000; ++t, ++steps) {
        MctsRootSearch search(&mcts, 1.0, never);
        ASSERT_TRUE(rule.PlanStep({steps, t}, &search).ok());
        if (steps >= 1000) {
          late_traces += search.traces();
          ++late_steps;
        }
        min_traces = std::min(min_traces, search.traces());
        max_traces = std::max(max_traces, search.traces());
        // The tree is the world here: acting is moving its root.
        ASSERT_TRUE(mcts.Advance(mcts.ChooseAction()).ok());
        if (mcts.root_terminal()) break;
      }
    }
    const double mean = static_cast<double>(late_traces) / late_steps;
    EXPECT_NEAR(mean, n_mcts, 0.05 * n_mcts);
    EXPECT_LE(max_traces, 3 * n_mcts);
    EXPECT_LT(min_traces, max_traces);  // it does adapt
  }
}

}  // namespace
}  // namespace ponder
