// The visit cap counts what the re-rooted tree kept.
#include "planning/visit_cap_rule.h"

#include "gtest/gtest.h"
#include "tests/planning/scripted_search.h"

namespace ponder {
namespace {

int StepTraces(int n_mcts, int min, int reused) {
  VisitCapRule rule(n_mcts, min);
  ScriptedSearch search(2, {{0, 0.0}}, reused);
  EXPECT_TRUE(rule.PlanStep({}, &search).ok());
  return search.traces();
}

TEST(VisitCapRule, RunsNBarMinusTheKeptVisits) {
  EXPECT_EQ(StepTraces(16, 1, 0), 16);
  EXPECT_EQ(StepTraces(16, 1, 5), 11);
  EXPECT_EQ(StepTraces(16, 1, 15), 1);
  EXPECT_EQ(StepTraces(16, 1, 40), 1);
  EXPECT_EQ(StepTraces(16, 4, 14), 4);
  EXPECT_EQ(StepTraces(16, 4, 11), 5);
}

}  // namespace
}  // namespace ponder
