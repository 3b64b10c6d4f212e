// Playout-cap randomisation on a real search: its trace counts, weights,
// the realised mean and its determinism.
#include "planning/pcr_rule.h"

#include <cmath>
#include <memory>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "mcts/mcts.h"
#include "net/evaluator.h"
#include "planning/planning_rules.h"
#include "tests/planning/recording_search.h"
#include "tests/testing/toy_mdp.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

std::unique_ptr<PcrRule> Make(const PcrOptions& options, int n_mcts) {
  return std::make_unique<PcrRule>(options, n_mcts);
}

struct Step {
  int traces = 0;
  StepPlan plan;
};

// `steps` real steps, each a fresh search of its own (as at an episode's
// first step), under one episode seed.
std::vector<Step> Play(PcrRule& rule, uint64_t seed, int steps) {
  ToyMdp model = EndlessMdp(2);
  UniformEvaluator evaluator(1, 2);
  Mcts mcts(MctsOptions(), &model, &evaluator, /*seed=*/1);
  rule.StartEpisode(seed);
  std::vector<Step> out;
  for (int t = 0; t < steps; ++t) {
    model.Reset(0);
    EXPECT_TRUE(mcts.StartEpisode(model.Save()).ok());
    RecordingSearch search(&mcts);
    absl::StatusOr<StepPlan> plan = rule.PlanStep({.episode_step = t}, &search);
    EXPECT_TRUE(plan.ok()) << plan.status();
    EXPECT_EQ(mcts.root_visits(), search.traces());
    out.push_back({search.traces(), plan.value_or(StepPlan())});
  }
  return out;
}

TEST(PlayoutCap, TraceCountsFollowFromTheProbabilityAndTheRatio) {
  // KataGo's p = 0.25 and 100/600: n_full = 8 / (0.25 + 0.75 / 6) = 21.3,
  // n_cheap = round(3.56) = 4, and n_full = (8 - 0.75 * 4) / 0.25 = 20.
  std::unique_ptr<PcrRule> katago = Make(PcrOptions(), 8);
  EXPECT_EQ(katago->cheap_traces(), 4);
  EXPECT_DOUBLE_EQ(katago->full_traces(), 20.0);
  // round(0.25 * 10 / 0.55) = 5; (10 - 0.6 * 5) / 0.4 = 17.5.
  std::unique_ptr<PcrRule> odd =
      Make({.full_probability = 0.4, .cheap_ratio = 0.25}, 10);
  EXPECT_EQ(odd->cheap_traces(), 5);
  EXPECT_DOUBLE_EQ(odd->full_traces(), 17.5);
  // A cheap search runs at least one trace.
  std::unique_ptr<PcrRule> one = Make(PcrOptions(), 1);
  EXPECT_EQ(one->cheap_traces(), 1);
  EXPECT_DOUBLE_EQ(one->full_traces(), 1.0);
}

// Cheap steps train the value only, with the set weight; full steps train
// both; the full share is p and the mean traces per step n_mcts, the
// fractional n_full rounded both ways.
TEST(PlayoutCap, RealisedMeanConvergesToTheTargetWithTheWeights) {
  std::unique_ptr<PcrRule> rule = Make({.full_probability = 0.4,
                                        .cheap_ratio = 0.25,
                                        .cheap_value_weight = 0.5f},
                                       10);
  constexpr int kSteps = 4000;
  const std::vector<Step> steps = Play(*rule, /*seed=*/7, kSteps);
  int full = 0, rounded_down = 0, rounded_up = 0;
  double traces = 0.0;
  for (const Step& step : steps) {
    traces += step.traces;
    EXPECT_TRUE(step.plan.policy.empty());
    EXPECT_EQ(step.plan.action, -1);
    if (step.traces == 5) {
      EXPECT_EQ(step.plan.policy_weight, 0.0f);
      EXPECT_EQ(step.plan.value_weight, 0.5f);
      continue;
    }
    ASSERT_TRUE(step.traces == 17 || step.traces == 18) << step.traces;
    EXPECT_EQ(step.plan.policy_weight, 1.0f);
    EXPECT_EQ(step.plan.value_weight, 1.0f);
    ++full;
    ++(step.traces == 17 ? rounded_down : rounded_up);
  }
  // Standard errors: 0.008 for the share, 0.1 for the mean.
  EXPECT_NEAR(static_cast<double>(full) / kSteps, 0.4, 0.03);
  EXPECT_NEAR(traces / kSteps, 10.0, 0.4);
  EXPECT_NEAR(static_cast<double>(rounded_up) / full, 0.5, 0.06);
  EXPECT_GT(rounded_down, 0);
}

TEST(PlayoutCap, OnlyFullSearchesAtProbabilityOneIsTheFixedRule) {
  std::unique_ptr<PcrRule> rule = Make({.full_probability = 1.0}, 12);
  for (const Step& step : Play(*rule, 3, 50)) {
    EXPECT_EQ(step.traces, 12);
    EXPECT_EQ(step.plan.policy_weight, 1.0f);
    EXPECT_EQ(step.plan.value_weight, 1.0f);
  }
}

TEST(PlayoutCap, TheEpisodeSeedDecidesEveryDraw) {
  std::unique_ptr<PcrRule> rule = Make(PcrOptions(), 9);
  auto trace_counts = [&](uint64_t seed) {
    std::vector<int> counts;
    for (const Step& step : Play(*rule, seed, 64))
      counts.push_back(step.traces);
    return counts;
  };
  const std::vector<int> first = trace_counts(11);
  EXPECT_EQ(trace_counts(11), first);  // restarted by StartEpisode
  EXPECT_NE(trace_counts(12), first);
}

TEST(PlayoutCap, BadSettingsAreRefusedByName) {
  struct Case {
    PcrOptions options;
    int n_mcts;
    const char* message;
  };
  const Case cases[] = {
      {{.full_probability = 0.0},
       8,
       "--pcr_full_probability must be in (0, 1]"},
      {{.full_probability = 1.5}, 8, "--pcr_full_probability"},
      {{.full_probability = NAN}, 8, "--pcr_full_probability"},
      {{.cheap_ratio = 0.0}, 8, "--pcr_cheap_ratio must be in (0, 1]"},
      {{.cheap_ratio = 1.25}, 8, "--pcr_cheap_ratio"},
      {{.cheap_value_weight = -0.5f},
       8,
       "--pcr_cheap_value_weight must be in [0, 1]"},
      {{.cheap_value_weight = NAN}, 8, "--pcr_cheap_value_weight"},
      {PcrOptions(), 0, "--n_mcts must be >= 1"},
  };
  for (const Case& c : cases) {
    absl::StatusOr<std::unique_ptr<PlanningRule>> rule =
        MakePlanningRule({.rule = "pcr", .pcr = c.options}, c.n_mcts, 2);
    EXPECT_EQ(rule.status().code(), absl::StatusCode::kInvalidArgument)
        << c.message;
    EXPECT_THAT(rule.status().message(), HasSubstr(c.message));
  }
}

}  // namespace
}  // namespace ponder
