// The rule a run's settings name.
#include "planning/planning_rules.h"

#include "gtest/gtest.h"
#include "tests/planning/scripted_search.h"

namespace ponder {
namespace {

TEST(MakePlanningBudget, BuildsEveryRuleOfThisBuild) {
  for (PlanningRule rule : {PlanningRule::kFixed, PlanningRule::kPaper,
                            PlanningRule::kVisitCap, PlanningRule::kKl}) {
    SCOPED_TRACE(PlanningRuleName(rule));
    PlanningOptions options;
    options.rule = rule;
    absl::StatusOr<std::unique_ptr<PlanningBudget>> budget =
        MakePlanningBudget(options, 8, 2);
    ASSERT_TRUE(budget.ok()) << budget.status();
    ScriptedSearch search(2, {{0, 1.0}, {1, 0.0}});
    ASSERT_TRUE((*budget)->PlanStep({}, &search).ok());
    EXPECT_GE(search.traces(), 1);
    EXPECT_LE(search.traces(), PlanningMaxTraces(options, 8));
  }
}

TEST(MakePlanningBudget, RefusesBadSettings) {
  PlanningOptions options;
  EXPECT_EQ(MakePlanningBudget(options, 0, 2).status().code(),
            absl::StatusCode::kInvalidArgument);
  options.paper_max = 3;  // below paper_min
  EXPECT_EQ(MakePlanningBudget(options, 8, 2).status().code(),
            absl::StatusCode::kInvalidArgument);
  options = {};
  options.kl_pace = -1.0;
  EXPECT_EQ(MakePlanningBudget(options, 8, 2).status().code(),
            absl::StatusCode::kInvalidArgument);
  options = {};
  options.rule = PlanningRule::kPcr;
  options.pcr.full_probability = 0.0;
  EXPECT_EQ(MakePlanningBudget(options, 8, 2).status().code(),
            absl::StatusCode::kInvalidArgument);
  options = {};
  options.rule = PlanningRule::kGumbel;
  options.gumbel.c_scale = 0.0;
  EXPECT_EQ(MakePlanningBudget(options, 8, 2).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(PlanningRule, NamesRoundTrip) {
  for (PlanningRule rule :
       {PlanningRule::kFixed, PlanningRule::kPaper, PlanningRule::kVisitCap,
        PlanningRule::kKl, PlanningRule::kPcr, PlanningRule::kGumbel}) {
    PlanningRule back = PlanningRule::kFixed;
    std::string error;
    ASSERT_TRUE(AbslParseFlag(AbslUnparseFlag(rule), &back, &error));
    EXPECT_EQ(back, rule);
  }
  PlanningRule rule;
  std::string error;
  EXPECT_FALSE(AbslParseFlag("adaptive", &rule, &error));
}

}  // namespace
}  // namespace ponder
