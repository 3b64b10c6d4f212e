// The registry of planning rules: every rule it lists builds and keeps to
// its trace bound, and settings out of range are refused by flag name.
#include "planning/planning_rules.h"

#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "mcts/mcts.h"
#include "net/evaluator.h"
#include "tests/planning/recording_search.h"
#include "tests/testing/toy_mdp.h"

namespace ponder {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(PlanningRules, ListsEveryRuleOfThisBuildInOrder) {
  EXPECT_THAT(PlanningRuleNames(), ElementsAre("fixed", "paper", "visit_cap",
                                               "kl", "pcr", "gumbel"));
  for (const std::string& name : PlanningRuleNames()) {
    ASSERT_NE(FindPlanningRule(name), nullptr) << name;
    EXPECT_EQ(FindPlanningRule(name)->name, name);
  }
  EXPECT_EQ(FindPlanningRule("adaptive"), nullptr);
}

TEST(MakePlanningRule, BuildsEveryRuleWithinItsTraceBound) {
  for (const std::string& name : PlanningRuleNames()) {
    SCOPED_TRACE(name);
    PlanningOptions options;
    options.rule = name;
    absl::StatusOr<std::unique_ptr<PlanningRule>> rule =
        MakePlanningRule(options, 8, 2);
    ASSERT_TRUE(rule.ok()) << rule.status();
    ToyMdp model = EndlessMdp(2);
    UniformEvaluator evaluator(1, 2);
    Mcts mcts(MctsOptions(), &model, &evaluator, /*seed=*/1);
    model.Reset(0);
    ASSERT_TRUE(mcts.StartEpisode(model.Save()).ok());
    RecordingSearch search(&mcts);
    absl::StatusOr<StepPlan> plan = (*rule)->PlanStep({}, &search);
    ASSERT_TRUE(plan.ok()) << plan.status();
    EXPECT_GE(search.traces(), 1);
    EXPECT_LE(search.traces(), PlanningMaxTraces(options, 8));
  }
}

TEST(MakePlanningRule, RefusesBadSettingsByName) {
  PlanningOptions options;
  EXPECT_THAT(MakePlanningRule(options, 0, 2).status().message(),
              HasSubstr("--n_mcts"));
  options.rule = "adaptive";
  EXPECT_EQ(MakePlanningRule(options, 8, 2).status().message(),
            "--planning must be one of fixed, paper, visit_cap, kl, pcr, "
            "gumbel (got 'adaptive')");
  options = {.rule = "paper", .paper_max = 3};  // below paper_min
  EXPECT_EQ(MakePlanningRule(options, 8, 2).status().message(),
            "--paper_max (3) must be >= --paper_min (9)");
  options = {.rule = "kl", .kl_pace = -1.0};
  EXPECT_EQ(MakePlanningRule(options, 8, 2).status().message(),
            "--kl_pace must be finite and > 0 (got '-1')");
  // Only the chosen rule's options: fixed has none.
  options.rule = "fixed";
  EXPECT_TRUE(MakePlanningRule(options, 8, 2).ok());
}

TEST(CheckRulesTogether, ChecksEveryRuleWhicheverIsChosen) {
  EXPECT_TRUE(CheckRulesTogether(PlanningOptions()).ok());
  EXPECT_THAT(CheckRulesTogether({.rule = "fixed", .paper_max = 3}).message(),
              HasSubstr("--paper_max"));
}

}  // namespace
}  // namespace ponder
