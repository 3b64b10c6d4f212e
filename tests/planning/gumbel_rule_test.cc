// The Gumbel root rule on real searches of small known trees: the trace
// allocation of sequential halving, the completed-Q target and its
// determinism.
#include "planning/gumbel_rule.h"

#include <algorithm>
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

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Priors and value by state (the toy observation is the state index).
class TableEvaluator final : public Evaluator {
 public:
  TableEvaluator(std::vector<std::vector<float>> priors,
                 std::vector<float> values)
      : priors_(std::move(priors)), values_(std::move(values)) {}
  int observation_size() const override { return 1; }
  int num_actions() const override {
    return static_cast<int>(priors_[0].size());
  }
  void Evaluate(absl::Span<const float> observations, int batch,
                absl::Span<float> priors, absl::Span<float> values) override {
    for (int i = 0; i < batch; ++i) {
      const size_t state = static_cast<size_t>(observations[i]);
      const size_t row = std::min(state, priors_.size() - 1);
      std::copy(priors_[row].begin(), priors_[row].end(),
                priors.begin() + i * num_actions());
      values[i] = values_[row];
    }
  }

 private:
  std::vector<std::vector<float>> priors_;
  std::vector<float> values_;
};

// One step from state 0: action a ends the episode paying rewards[a].
ToyMdp OneStep(const std::vector<double>& rewards) {
  std::vector<ToyTransition> row;
  for (double reward : rewards) row.push_back({-1, reward});
  return ToyMdp({row});
}

std::unique_ptr<GumbelRule> Make(const GumbelOptions& options, int n_mcts) {
  return std::make_unique<GumbelRule>(options, n_mcts);
}

struct Outcome {
  StepPlan plan;
  std::vector<RecordingSearch::Call> calls;
  std::vector<int> visits;  // the root's, by action
};

// The first step of an episode seeded `seed`.
Outcome PlanFirstStep(ToyMdp model, Evaluator& evaluator,
                      const GumbelOptions& options, int n_mcts, uint64_t seed) {
  Mcts mcts(MctsOptions(), &model, &evaluator, /*seed=*/1);
  model.Reset(0);
  EXPECT_TRUE(mcts.StartEpisode(model.Save()).ok());
  std::unique_ptr<GumbelRule> rule = Make(options, n_mcts);
  rule->StartEpisode(seed);
  RecordingSearch search(&mcts);
  absl::StatusOr<StepPlan> plan = rule->PlanStep({}, &search);
  EXPECT_TRUE(plan.ok()) << plan.status();
  EXPECT_EQ(search.traces(), n_mcts);
  Outcome outcome{plan.value_or(StepPlan()), search.calls(), {}};
  for (const ActionStats& stats : search.RootStats()) {
    outcome.visits.push_back(stats.visits);
  }
  return outcome;
}

std::vector<int> Traces(const std::vector<RecordingSearch::Call>& calls) {
  std::vector<int> traces;
  for (const RecordingSearch::Call& call : calls) traces.push_back(call.traces);
  return traces;
}

// k = 4, n = 16: two phases of 8 traces, 2 per action among 4, then 4 per
// action among the best 2, and the action is one of those 2.
TEST(GumbelRoot, SequentialHalvingSplitsTheTracesExactly) {
  UniformEvaluator evaluator(1, 4);
  for (uint64_t seed : {1, 2, 3}) {
    const Outcome outcome =
        PlanFirstStep(OneStep({0.0, 0.3, 1.0, 0.6}), evaluator,
                      {.considered_actions = 4}, 16, seed);
    ASSERT_THAT(Traces(outcome.calls), ElementsAre(2, 2, 2, 2, 4, 4));
    std::vector<int> first_phase;
    for (int i = 0; i < 4; ++i) first_phase.push_back(outcome.calls[i].action);
    std::sort(first_phase.begin(), first_phase.end());
    EXPECT_THAT(first_phase, ElementsAre(0, 1, 2, 3));
    std::vector<int> visits = outcome.visits;
    std::sort(visits.begin(), visits.end());
    EXPECT_THAT(visits, ElementsAre(2, 2, 6, 6));
    // sigma(q_hat) = 52 q_hat separates the rewards far beyond the noise:
    // the best two go on and the best wins.
    EXPECT_EQ(outcome.visits[2], 6);
    EXPECT_EQ(outcome.visits[3], 6);
    EXPECT_EQ(outcome.plan.action, 2);
  }
}

// Uneven splits: the remainder goes one trace each to the best ranked, and
// k is capped by the actions and by the traces.
TEST(GumbelRoot, RemaindersAndCapsOnTheConsideredActions) {
  UniformEvaluator three(1, 3);
  // k = 3: phases of 3 and 4 traces, 1 each, then 2 each for the best 2.
  Outcome outcome =
      PlanFirstStep(OneStep({0.0, 1.0, 0.5}), three, GumbelOptions(), 7, 5);
  EXPECT_THAT(Traces(outcome.calls), ElementsAre(1, 1, 1, 2, 2));
  EXPECT_EQ(outcome.plan.action, 1);
  // k = min(16, 3, 2) = 2: one phase of one trace each.
  outcome =
      PlanFirstStep(OneStep({0.0, 1.0, 0.5}), three, GumbelOptions(), 2, 5);
  EXPECT_THAT(Traces(outcome.calls), ElementsAre(1, 1));
  // k = 2 of 2 actions, 5 traces: 3 to the first ranked, 2 to the other.
  UniformEvaluator two(1, 2);
  outcome = PlanFirstStep(OneStep({0.0, 1.0}), two, GumbelOptions(), 5, 5);
  EXPECT_THAT(Traces(outcome.calls), ElementsAre(3, 2));
  // k = 1: every trace through the one sampled action, which is the action.
  outcome = PlanFirstStep(OneStep({0.0, 1.0, 0.5}), three,
                          {.considered_actions = 1}, 6, 5);
  ASSERT_THAT(Traces(outcome.calls), ElementsAre(6));
  EXPECT_EQ(outcome.plan.action, outcome.calls[0].action);
}

// The one-step tree of OneStep({0, 1, 0.5}) with k = 2 and n = 4: actions 0
// and 1 get 2 traces each, action 2 none, so the completed Q is
// (0, 1, v_mix) and sigma = (50 + 2) * c_scale * (q - 0) / spread.
const std::vector<float> kTargetPriors = {0.6f, 0.4f - 1e-6f, 1e-6f};

Outcome PlanTargetStep(const GumbelOptions& options) {
  TableEvaluator evaluator({kTargetPriors}, {0.2f});
  return PlanFirstStep(OneStep({0.0, 1.0, 0.5}), evaluator, options, 4, 9);
}

// The target pi(a) exp(52 q(a) / spread), normalised, against the plan's.
void ExpectTarget(const Outcome& outcome, double spread) {
  ASSERT_THAT(outcome.visits, ElementsAre(2, 2, 0));
  const std::vector<float>& pi = kTargetPriors;
  const double v_mix = (0.2f + 4.0 / (pi[0] + pi[1]) * pi[1]) / 5.0;
  const double q[3] = {0.0, 1.0, v_mix};
  double weights[3], total = 0.0;
  for (int a = 0; a < 3; ++a) {
    weights[a] = pi[a] * std::exp(52.0 * (q[a] - 1.0) / spread);
    total += weights[a];
  }
  ASSERT_EQ(outcome.plan.policy.size(), 3u);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(outcome.plan.policy[a], weights[a] / total,
                1e-6 * weights[a] / total + 1e-30)
        << a;
  }
}

// Mctx's rescaling: the root's own spread, 1.
TEST(GumbelRoot, TheTargetIsTheSoftmaxOfLogitsPlusSigmaOfCompletedQ) {
  const Outcome outcome = PlanTargetStep({.considered_actions = 2});
  ExpectTarget(outcome, /*spread=*/1.0);
  EXPECT_EQ(outcome.plan.action, 1);
}

// A floor above the root's spread (the search's return scale is 1 at a
// fresh search's first step) divides Q by the floor instead, softening the
// target; one below it changes nothing.
TEST(GumbelRoot, ASpreadFloorAboveTheRootsSpreadSoftensTheTarget) {
  const Outcome floored =
      PlanTargetStep({.considered_actions = 2, .spread_floor = 4.0});
  ExpectTarget(floored, /*spread=*/4.0);
  EXPECT_GT(floored.plan.policy[0], 1e-6);  // no longer one-hot

  const Outcome mctx = PlanTargetStep({.considered_actions = 2});
  const Outcome below =
      PlanTargetStep({.considered_actions = 2, .spread_floor = 0.5});
  EXPECT_EQ(below.plan.policy, mctx.plan.policy);
  EXPECT_EQ(below.plan.action, mctx.plan.action);
}

// On a deeper tree, for many seeds: the target is a distribution, the
// action was searched in this step, and a seed gives the same step again.
TEST(GumbelRoot, TargetsAreDistributionsAndSeedsDecideTheStep) {
  UniformEvaluator evaluator(1, 3);
  std::vector<int> first_actions;
  for (uint64_t seed = 0; seed < 12; ++seed) {
    const Outcome outcome =
        PlanFirstStep(ChainMdp(4), evaluator, GumbelOptions(), 8, seed);
    double sum = 0.0;
    for (float p : outcome.plan.policy) {
      EXPECT_GE(p, 0.0f);
      sum += p;
    }
    EXPECT_NEAR(sum, 1.0, 1e-6) << seed;
    ASSERT_GE(outcome.plan.action, 0);
    EXPECT_GT(outcome.visits[outcome.plan.action], 0) << seed;
    first_actions.push_back(outcome.calls[0].action);

    const Outcome again =
        PlanFirstStep(ChainMdp(4), evaluator, GumbelOptions(), 8, seed);
    EXPECT_EQ(again.plan.policy, outcome.plan.policy);
    EXPECT_EQ(again.plan.action, outcome.plan.action);
    EXPECT_EQ(again.visits, outcome.visits);
  }
  // Uniform priors: the noise alone orders the actions, and seeds differ.
  std::sort(first_actions.begin(), first_actions.end());
  EXPECT_NE(first_actions.front(), first_actions.back());
}

TEST(GumbelRoot, BadSettingsAreRefusedByName) {
  struct Case {
    GumbelOptions options;
    int n_mcts;
    const char* message;
  };
  const Case cases[] = {
      {{.considered_actions = 0},
       8,
       "--gumbel_considered_actions must be >= 1"},
      {{.c_visit = -1.0}, 8, "--gumbel_c_visit must be finite and >= 0"},
      {{.c_visit = INFINITY}, 8, "--gumbel_c_visit"},
      {{.c_scale = 0.0}, 8, "--gumbel_c_scale must be finite and > 0"},
      {{.c_scale = NAN}, 8, "--gumbel_c_scale"},
      {{.spread_floor = -0.5},
       8,
       "--gumbel_spread_floor must be finite and >= 0"},
      {{.spread_floor = INFINITY}, 8, "--gumbel_spread_floor"},
      {GumbelOptions(), 0, "--n_mcts must be >= 1"},
  };
  for (const Case& c : cases) {
    absl::StatusOr<std::unique_ptr<PlanningRule>> rule =
        MakePlanningRule({.rule = "gumbel", .gumbel = c.options}, c.n_mcts, 2);
    EXPECT_EQ(rule.status().code(), absl::StatusCode::kInvalidArgument)
        << c.message;
    EXPECT_THAT(rule.status().message(), HasSubstr(c.message));
  }
}

}  // namespace
}  // namespace ponder
