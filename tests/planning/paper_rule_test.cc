// The original's variance rule, step by step on scripted returns.
#include "planning/paper_rule.h"

#include <cmath>
#include <vector>

#include "gtest/gtest.h"
#include "tests/planning/scripted_search.h"

namespace ponder {
namespace {

// `base` traces whose returns are alternately +spread and -spread: their
// population variance is spread^2.
std::vector<ScriptedTrace> Spread(int base, double spread) {
  std::vector<ScriptedTrace> script;
  for (int i = 0; i < base; ++i)
    script.push_back({0, i % 2 ? spread : -spread});
  return script;
}

int StepTraces(PaperRule& rule, double spread,
               std::vector<int>* runs = nullptr) {
  ScriptedSearch search(2, Spread(16, spread));
  EXPECT_TRUE(rule.PlanStep({}, &search).ok());
  if (runs != nullptr) *runs = search.runs();
  return search.traces();
}

TEST(PaperRule, RunsWhatTheVarianceRatioAsks) {
  PaperRule rule(16, 9, 64);
  // Step 1: variance 4 against the starting 1.0: ratio 4, ceil(54) = 54.
  std::vector<int> runs;
  EXPECT_EQ(StepTraces(rule, 2.0, &runs), 16 + 54);
  EXPECT_EQ(runs, (std::vector<int>{16, 54}));
  // The first variance replaced 1.0: the mean is 4.
  EXPECT_EQ(rule.State(), (std::vector<double>{4.0, 1.0}));
  // Step 2: variance 1, ratio 1/4: ceil(3.375) = 4 <= 9, no more traces.
  EXPECT_EQ(StepTraces(rule, 1.0, &runs), 16);
  EXPECT_EQ(runs, (std::vector<int>{16}));
  EXPECT_EQ(rule.State(), (std::vector<double>{2.5, 2.0}));
  // Step 3: variance 9, ratio 9 / 2.5 = 3.6: ceil(48.6) = 49.
  EXPECT_EQ(StepTraces(rule, 3.0), 16 + 49);
  // Step 4: variance 100 against (4 + 1 + 9) / 3: capped at 64.
  EXPECT_EQ(StepTraces(rule, 10.0), 16 + 64);
  EXPECT_DOUBLE_EQ(rule.State()[0], (4.0 + 1.0 + 9.0 + 100.0) / 4.0);
}

TEST(PaperRule, RunsMinTracesOnlyWhenAskedForMoreThanMin) {
  // ratio 1 at the first step: ceil(1.5 * 6) = 9 > 6.
  PaperRule above(4, 6, 20);
  EXPECT_EQ(StepTraces(above, 1.0), 4 + 9);
  // ratio 0.5625: ceil(1.5 * 2 * 0.5625) = 2, which is not above min 2.
  PaperRule at(16, 2, 64);
  std::vector<int> runs;
  EXPECT_EQ(StepTraces(at, 0.75, &runs), 16);
  EXPECT_EQ(runs, (std::vector<int>{16}));
}

TEST(PaperRule, ZeroVarianceFromTheStartRunsNoMore) {
  PaperRule rule(16, 9, 64);
  EXPECT_EQ(StepTraces(rule, 0.0), 16);       // ratio 0 / 1
  EXPECT_EQ(StepTraces(rule, 0.0), 16);       // 0 / 0 counts as 0
  EXPECT_EQ(StepTraces(rule, 1.0), 16 + 64);  // 1 / 0: as much as allowed
}

TEST(PaperRule, AStoppedStepLeavesTheStateAlone) {
  PaperRule rule(16, 9, 64);
  ScriptedSearch search(2, Spread(16, 2.0), 0, /*stop_after=*/10);
  ASSERT_TRUE(rule.PlanStep({}, &search).ok());
  EXPECT_EQ(search.traces(), 10);
  EXPECT_EQ(rule.State(), (std::vector<double>{1.0, 0.0}));
}

TEST(PaperRule, RestoresItsState) {
  PaperRule rule(16, 9, 64);
  StepTraces(rule, 2.0);
  StepTraces(rule, 1.0);
  PaperRule copy(16, 9, 64);
  ASSERT_TRUE(copy.Restore(rule.State()).ok());
  EXPECT_EQ(StepTraces(copy, 3.0), StepTraces(rule, 3.0));
  EXPECT_EQ(copy.State(), rule.State());
  EXPECT_FALSE(copy.Restore({}).ok());
  EXPECT_FALSE(copy.Restore({-1.0, 2.0}).ok());
  EXPECT_FALSE(copy.Restore({1.0, 2.5}).ok());
  EXPECT_FALSE(copy.Restore({std::nan(""), 2.0}).ok());
}

}  // namespace
}  // namespace ponder
