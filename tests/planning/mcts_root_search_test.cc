// The player's RootSearch over a real Mcts, and the fixed rule through it.
#include "planning/mcts_root_search.h"

#include <memory>
#include <vector>

#include "gtest/gtest.h"
#include "net/evaluator.h"
#include "planning/fixed_rule.h"
#include "planning/planning_rule.h"
#include "tests/testing/toy_mdp.h"

namespace ponder {
namespace {

// A search of TrapMdp, started at its first state.
struct TrapSearch {
  TrapSearch() {
    mdp.Reset(0);
    started = mcts.StartEpisode(mdp.Save()).ok();
  }
  ToyMdp mdp = TrapMdp();
  UniformEvaluator evaluator{1, 2};
  Mcts mcts{MctsOptions(), &mdp, &evaluator, /*seed=*/1};
  bool started = false;
};

TEST(MctsRootSearch, CountsTracesAndStopsWhenTold) {
  TrapSearch trap;
  ASSERT_TRUE(trap.started);
  Mcts& mcts = trap.mcts;
  int calls = 0;
  auto eighth_call = [&] { return ++calls > 7; };
  MctsRootSearch search(&mcts, /*c=*/1.0, eighth_call);
  EXPECT_EQ(search.num_actions(), 2);
  EXPECT_EQ(search.reused_visits(), 0);
  EXPECT_EQ(search.Run(4).value(), 4);
  EXPECT_FALSE(search.stopped());
  EXPECT_EQ(search.Run(0).value(), 0);
  EXPECT_FALSE(search.stopped());
  EXPECT_EQ(search.Run(5).value(), 3);  // the 8th call says stop
  EXPECT_TRUE(search.stopped());
  EXPECT_EQ(search.traces(), 7);
  EXPECT_EQ(search.step_returns().size(), 7u);
  const std::vector<ActionStats> root = search.RootStats();
  ASSERT_EQ(root.size(), 2u);
  EXPECT_EQ(root[0].visits + root[1].visits, 7);
  EXPECT_EQ(search.root_value(), 0.0f);
}

TEST(MctsRootSearch, RunThroughSendsEveryTraceThroughTheAction) {
  TrapSearch trap;
  ASSERT_TRUE(trap.started);
  auto never = [] { return false; };
  MctsRootSearch search(&trap.mcts, /*c=*/1.0, never);
  ASSERT_EQ(search.Run(2).value(), 2);
  const std::vector<ActionStats> before = search.RootStats();
  EXPECT_EQ(search.RunThrough(1, 3).value(), 3);
  EXPECT_EQ(search.traces(), 5);
  EXPECT_EQ(search.step_returns().size(), 5u);
  const std::vector<ActionStats> after = search.RootStats();
  EXPECT_EQ(after[0].visits, before[0].visits);
  EXPECT_EQ(after[1].visits, before[1].visits + 3);
  EXPECT_FALSE(search.stopped());
}

TEST(MctsRootSearch, SeesTheVisitsKeptFromTheLastStep) {
  TrapSearch trap;
  ASSERT_TRUE(trap.started);
  Mcts& mcts = trap.mcts;
  auto never = [] { return false; };
  ASSERT_TRUE(mcts.Search(20, 1.0, never).ok());
  const int kept = mcts.ActionStatsAt({}).value()[kTrapGreedy].visits - 1;
  ASSERT_TRUE(mcts.Advance(kTrapGreedy).ok());
  MctsRootSearch search(&mcts, 1.0, never);
  EXPECT_EQ(search.reused_visits(), kept);
  EXPECT_TRUE(search.step_returns().empty());
}

TEST(FixedRule, RunsTheSameTracesEveryStep) {
  ToyMdp mdp = EndlessMdp(3);
  UniformEvaluator evaluator(1, mdp.num_actions());
  Mcts mcts(MctsOptions(), &mdp, &evaluator, /*seed=*/1);
  mdp.Reset(0);
  ASSERT_TRUE(mcts.StartEpisode(mdp.Save()).ok());
  FixedRule rule(8);
  auto never = [] { return false; };
  for (int t = 0; t < 3; ++t) {
    MctsRootSearch search(&mcts, 1.0, never);
    absl::StatusOr<StepPlan> plan = rule.PlanStep({t, t}, &search);
    ASSERT_TRUE(plan.ok()) << plan.status();
    EXPECT_EQ(search.traces(), 8);
    EXPECT_TRUE(plan->policy.empty());
    EXPECT_EQ(plan->action, -1);
    EXPECT_EQ(plan->policy_weight, 1.0f);
    ASSERT_TRUE(mcts.Advance(0).ok());
  }
  EXPECT_TRUE(rule.State().empty());
  EXPECT_TRUE(rule.Restore({}).ok());
  EXPECT_FALSE(rule.Restore({1.0}).ok());
}

}  // namespace
}  // namespace ponder
