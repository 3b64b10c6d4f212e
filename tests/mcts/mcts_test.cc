// The search on small deterministic MDPs with known answers.
#include "mcts/mcts.h"

#include <cmath>
#include <numeric>
#include <vector>

#include "gtest/gtest.h"
#include "mcts/exploration.h"
#include "net/evaluator.h"
#include "tests/testing/toy_mdp.h"

namespace ponder {
namespace {

constexpr auto kNeverStop = [] { return false; };

int MostVisited(const std::vector<ActionStats>& stats) {
  int best = 0;
  for (int a = 1; a < static_cast<int>(stats.size()); ++a) {
    if (stats[a].visits > stats[best].visits) best = a;
  }
  return best;
}

// Every node's action statistics, depth first, for whole-tree comparisons.
void CollectTree(const Mcts& search, std::vector<int>* path,
                 std::vector<ActionStats>* out) {
  absl::StatusOr<std::vector<ActionStats>> stats = search.ActionStatsAt(*path);
  if (!stats.ok()) return;  // terminal
  out->insert(out->end(), stats->begin(), stats->end());
  for (int a = 0; a < static_cast<int>(stats->size()); ++a) {
    if (!(*stats)[a].expanded) continue;
    path->push_back(a);
    CollectTree(search, path, out);
    path->pop_back();
  }
}

std::vector<ActionStats> WholeTree(const Mcts& search) {
  std::vector<int> path;
  std::vector<ActionStats> out;
  CollectTree(search, &path, &out);
  return out;
}

class SearchOn : public ::testing::Test {
 protected:
  void Start(ToyMdp mdp, uint64_t seed = 1, MctsOptions options = {}) {
    mdp_ = std::make_unique<ToyMdp>(std::move(mdp));
    evaluator_ = std::make_unique<UniformEvaluator>(1, mdp_->num_actions());
    mdp_->Reset(0);
    search_ =
        std::make_unique<Mcts>(options, mdp_.get(), evaluator_.get(), seed);
    ASSERT_TRUE(search_->StartEpisode(mdp_->Save()).ok());
  }
  int Run(int traces, double c = 1.0) {
    absl::StatusOr<int> ran = search_->Search(traces, c, kNeverStop);
    EXPECT_TRUE(ran.ok()) << ran.status();
    return ran.value_or(0);
  }
  std::vector<ActionStats> Root() const {
    return search_->ActionStatsAt({}).value();
  }

  std::unique_ptr<ToyMdp> mdp_;
  std::unique_ptr<UniformEvaluator> evaluator_;
  std::unique_ptr<Mcts> search_;
};

TEST_F(SearchOn, ChainFindsTheFarReward) {
  Start(ChainMdp(5));
  Run(600);
  EXPECT_EQ(MostVisited(Root()), kChainRight);
  RootTargets targets = search_->Targets();
  EXPECT_GT(targets.policy[kChainRight], 0.5f);
  EXPECT_GT(Root()[kChainRight].q, 0.5);  // the reward was backed up
}

// A planning rule reads each step's returns and the visits kept from the
// step before (planning/planning_rule.h).
TEST_F(SearchOn, KeepsTheStepsReturnsAndTheReusedVisits) {
  Start(TrapMdp());
  EXPECT_EQ(search_->reused_visits(), 0);
  Run(5);
  Run(7);
  ASSERT_EQ(search_->step_returns().size(), 12u);
  // The returns are the raw ones the root's edges average.
  double sum = 0.0, q_sum = 0.0;
  for (double r : search_->step_returns()) sum += r;
  for (const ActionStats& stats : Root()) q_sum += stats.visits * stats.q;
  EXPECT_NEAR(sum, q_sum, 1e-12);
  // A greedy trace starts with +1 and meets -1s, a patient one 0 then 0.5.
  for (double r : search_->step_returns()) {
    EXPECT_TRUE(r == 1.0 || r == 0.0 || r == 0.5 || r == -1.0 || r == -2.0)
        << r;
  }
  // The trace that expanded the child ended there, the others went on.
  const int kept = Root()[kTrapGreedy].visits - 1;
  ASSERT_TRUE(search_->Advance(kTrapGreedy).ok());
  EXPECT_TRUE(search_->step_returns().empty());
  EXPECT_EQ(search_->reused_visits(), kept);
  EXPECT_EQ(search_->root_visits(), kept);
  Run(3);
  EXPECT_EQ(search_->step_returns().size(), 3u);
  ASSERT_TRUE(search_->StartEpisode(mdp_->Save()).ok());
  EXPECT_TRUE(search_->step_returns().empty());
  EXPECT_EQ(search_->reused_visits(), 0);
}

TEST_F(SearchOn, TrapIsAvoidedWithEnoughTraces) {
  Start(TrapMdp());
  Run(200);
  EXPECT_EQ(MostVisited(Root()), kTrapPatient);
  // The trace that expanded state 4 backed up its value 0; the rest 0.5.
  const ActionStats patient = Root()[kTrapPatient];
  EXPECT_NEAR(patient.q, 0.5 * (patient.visits - 1) / patient.visits, 1e-12);
  EXPECT_LT(Root()[kTrapGreedy].q, 0.0);
}

TEST_F(SearchOn, TargetsAreProperDistributions) {
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    Start(ChainMdp(4), seed);
    for (int traces : {1, 3, 17, 50}) {
      Run(traces);
      const RootTargets targets = search_->Targets();
      const std::vector<ActionStats> root = Root();
      ASSERT_EQ(targets.policy.size(), root.size());
      double sum = 0.0, value = 0.0;
      int total = 0;
      for (const ActionStats& a : root) total += a.visits;
      for (size_t a = 0; a < root.size(); ++a) {
        EXPECT_GE(targets.policy[a], 0.0f);
        EXPECT_NEAR(targets.policy[a],
                    static_cast<double>(root[a].visits) / total, 1e-6);
        sum += targets.policy[a];
        value += static_cast<double>(root[a].visits) / total * root[a].q;
      }
      EXPECT_NEAR(sum, 1.0, 1e-6);
      EXPECT_NEAR(targets.value, value, 1e-6);
    }
  }
}

TEST_F(SearchOn, TemperatureSharpensThePolicy) {
  MctsOptions cold;
  cold.temperature = 0.5;
  Start(ChainMdp(3), 1, cold);
  Run(40);
  const std::vector<ActionStats> root = Root();
  double sum = 0.0;
  for (const ActionStats& a : root) sum += std::pow(a.visits, 2.0);
  const RootTargets targets = search_->Targets();
  for (size_t a = 0; a < root.size(); ++a) {
    EXPECT_NEAR(targets.policy[a], std::pow(root[a].visits, 2.0) / sum, 1e-6);
  }
}

TEST_F(SearchOn, FreshTargetsAreUniformWithTheRootValue) {
  Start(ChainMdp(3));
  const RootTargets targets = search_->Targets();
  for (float p : targets.policy) EXPECT_FLOAT_EQ(p, 1.0f / 3.0f);
  EXPECT_EQ(targets.value, 0.0f);
}

TEST_F(SearchOn, EachTraceExpandsExactlyOneNode) {
  Start(EndlessMdp(3));
  for (int traces : {1, 10, 100}) {
    const size_t before = search_->node_count();
    Run(traces);
    EXPECT_EQ(search_->node_count(), before + traces);
  }
  EXPECT_EQ(search_->root_visits(), 111);
}

TEST_F(SearchOn, FirstChoiceAtAFreshRootIsUniform) {
  // sqrt(n(s)) = 0 at a fresh root and all Q are equal, so every action ties.
  std::vector<int> counts(3, 0);
  for (uint64_t seed = 0; seed < 300; ++seed) {
    Start(EndlessMdp(3), seed);
    Run(1);
    const std::vector<ActionStats> root = Root();
    for (int a = 0; a < 3; ++a) counts[a] += root[a].visits;
  }
  for (int count : counts) EXPECT_GT(count, 60);
}

TEST_F(SearchOn, SameSeedSameTree) {
  Start(ChainMdp(6), 42);
  Run(300);
  const std::vector<ActionStats> first = WholeTree(*search_);
  const RootTargets first_targets = search_->Targets();
  const int first_action = search_->ChooseAction();
  Start(ChainMdp(6), 42);
  Run(300);
  const std::vector<ActionStats> second = WholeTree(*search_);
  ASSERT_EQ(first.size(), second.size());
  for (size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].visits, second[i].visits);
    EXPECT_EQ(first[i].q, second[i].q);
    EXPECT_EQ(first[i].expanded, second[i].expanded);
  }
  EXPECT_EQ(first_targets.policy, search_->Targets().policy);
  EXPECT_EQ(first_action, search_->ChooseAction());
}

TEST_F(SearchOn, TreeReuseKeepsTheChosenSubtree) {
  Start(EndlessMdp(2));
  Run(3000);  // past the compaction threshold, so Advance compacts
  const std::vector<ActionStats> root = Root();
  const int action = MostVisited(root);
  std::vector<ActionStats> child = search_->ActionStatsAt({action}).value();
  std::vector<ActionStats> grandchild =
      search_->ActionStatsAt({action, 1}).value();
  const size_t before = search_->node_count();
  ASSERT_TRUE(search_->Advance(action).ok());
  EXPECT_LT(search_->node_count(), before);
  EXPECT_EQ(search_->episode_step(), 1);
  const std::vector<ActionStats> new_root = Root();
  const std::vector<ActionStats> new_child =
      search_->ActionStatsAt({1}).value();
  for (int a = 0; a < 2; ++a) {
    EXPECT_EQ(new_root[a].visits, child[a].visits);
    EXPECT_EQ(new_root[a].q, child[a].q);
    EXPECT_EQ(new_child[a].visits, grandchild[a].visits);
    EXPECT_EQ(new_child[a].q, grandchild[a].q);
  }
  // The trace that created the child ended there, so it saw one trace fewer.
  EXPECT_EQ(search_->root_visits(), root[action].visits - 1);
  // Searching on continues the kept statistics.
  Run(10);
  EXPECT_EQ(search_->root_visits(), root[action].visits - 1 + 10);
}

TEST_F(SearchOn, RootObservationFollowsAdvance) {
  Start(ChainMdp(5));
  Run(50);
  ASSERT_TRUE(search_->ActionStatsAt({kChainRight}).ok());
  ASSERT_TRUE(search_->Advance(kChainRight).ok());
  ASSERT_EQ(search_->RootObservation().size(), 1u);
  EXPECT_EQ(search_->RootObservation()[0], 1.0f);
}

// Two levels with fixed terminal rewards, so every recorded return can be
// recovered from the visit counts. State 0: action 0 -> state 1 (reward 1),
// action 1 terminates (reward 3). State 1: action 0 terminates (reward 2),
// action 1 terminates (reward 5).
ToyMdp TwoLevelMdp() {
  return ToyMdp({{{1, 1.0}, {-1, 3.0}}, {{-1, 2.0}, {-1, 5.0}}});
}

TEST_F(SearchOn, NormalisationMatchesHandComputedValues) {
  MctsOptions options;
  options.beta0 = 0.01;
  Start(TwoLevelMdp(), 3, options);
  EXPECT_EQ(search_->normalization().nu, 0.0);
  EXPECT_EQ(search_->normalization().eta, 1000.0);
  EXPECT_EQ(search_->normalization().sigma, 1.0);
  Run(12);
  std::vector<ActionStats> root = Root();
  std::vector<ActionStats> inner = search_->ActionStatsAt({0}).value();
  ASSERT_GT(root[0].visits, 1) << "the test needs state 1 searched";
  // Root returns: 3 through action 1; through action 0, 1 + V(state 1) = 1 on
  // the trace that expanded state 1, then 1 + 2 or 1 + 5.
  const int n = root[0].visits + root[1].visits;
  double sum = 3.0 * root[1].visits + 1.0 + 3.0 * inner[0].visits +
               6.0 * inner[1].visits;
  double square = 9.0 * root[1].visits + 1.0 + 9.0 * inner[0].visits +
                  36.0 * inner[1].visits;
  // t = 0: beta = 1, the statistics are replaced.
  double nu = sum / n, eta = square / n;
  ASSERT_TRUE(search_->Advance(0).ok());
  EXPECT_NEAR(search_->normalization().nu, nu, 1e-12);
  EXPECT_NEAR(search_->normalization().eta, eta, 1e-12);
  EXPECT_NEAR(search_->normalization().sigma, std::sqrt(eta - nu * nu), 1e-12);

  // t = 1: the new root's returns include those recorded before it became
  // the root.
  Run(7);
  inner = Root();
  const int m = inner[0].visits + inner[1].visits;
  sum = 2.0 * inner[0].visits + 5.0 * inner[1].visits;
  square = 4.0 * inner[0].visits + 25.0 * inner[1].visits;
  const double beta = 0.01 / (1.0 - std::pow(0.99, 2));
  nu = (1 - beta) * nu + beta * sum / m;
  eta = (1 - beta) * eta + beta * square / m;
  ASSERT_TRUE(search_->Advance(1).ok());
  EXPECT_NEAR(search_->normalization().nu, nu, 1e-12);
  EXPECT_NEAR(search_->normalization().eta, eta, 1e-12);
  EXPECT_NEAR(search_->normalization().sigma, std::sqrt(eta - nu * nu), 1e-12);
}

TEST_F(SearchOn, EqualReturnsKeepSigma) {
  // Every return is 0, so eta - nu^2 = 0: sigma must stay usable.
  Start(EndlessMdp(2));
  Run(20);
  ASSERT_TRUE(search_->Advance(0).ok());
  EXPECT_EQ(search_->normalization().nu, 0.0);
  EXPECT_EQ(search_->normalization().sigma, 1.0);
  EXPECT_EQ(Run(20), 20);
}

TEST_F(SearchOn, GammaDiscountsTheBackup) {
  MctsOptions options;
  options.gamma = 0.5;
  Start(TrapMdp(), 1, options);
  Run(100);
  // 0 + 0.5 * 0.5, except on the trace that expanded state 4 (0 + 0.5 * 0).
  const ActionStats patient = Root()[kTrapPatient];
  EXPECT_NEAR(patient.q, 0.25 * (patient.visits - 1) / patient.visits, 1e-12);
}

TEST_F(SearchOn, ShouldStopIsCheckedBeforeEveryTrace) {
  Start(ChainMdp(4));
  int calls = 0;
  absl::StatusOr<int> ran =
      search_->Search(100, 1.0, [&] { return ++calls > 5; });
  ASSERT_TRUE(ran.ok());
  EXPECT_EQ(*ran, 5);
  EXPECT_EQ(search_->root_visits(), 5);
}

TEST_F(SearchOn, ArgmaxActionTakesTheMostVisited) {
  MctsOptions options;
  options.argmax_action = true;
  Start(ChainMdp(4), 9, options);
  Run(200);
  EXPECT_EQ(search_->ChooseAction(), MostVisited(Root()));
}

TEST_F(SearchOn, SampledActionsFollowPi) {
  Start(TrapMdp());
  Run(30);
  const RootTargets targets = search_->Targets();
  std::vector<int> counts(2, 0);
  for (int i = 0; i < 4000; ++i) ++counts[search_->ChooseAction()];
  for (int a = 0; a < 2; ++a) {
    EXPECT_NEAR(counts[a] / 4000.0, targets.policy[a], 0.05);
  }
}

TEST_F(SearchOn, BadCallsAreErrors) {
  Start(ChainMdp(3));
  EXPECT_FALSE(search_->Search(-1, 1.0, kNeverStop).ok());
  EXPECT_FALSE(search_->Search(1, -1.0, kNeverStop).ok());
  EXPECT_FALSE(search_->Search(1, NAN, kNeverStop).ok());
  EXPECT_FALSE(search_->Advance(7).ok());
  EXPECT_EQ(search_->Advance(0).code(), absl::StatusCode::kFailedPrecondition);
  Run(30);
  ASSERT_TRUE(search_->Advance(kChainQuit).ok());  // into a terminal
  EXPECT_TRUE(search_->root_terminal());
  EXPECT_EQ(search_->Search(1, 1.0, kNeverStop).status().code(),
            absl::StatusCode::kFailedPrecondition);
}

// Forced traces all start with the given action, expand its child on the
// first trace and select as usual below it.
TEST_F(SearchOn, SearchThroughForcesOnlyTheFirstAction) {
  Start(ChainMdp(5));
  absl::StatusOr<int> ran =
      search_->SearchThrough(kChainRight, 7, 1.0, kNeverStop);
  ASSERT_TRUE(ran.ok()) << ran.status();
  EXPECT_EQ(*ran, 7);
  std::vector<ActionStats> root = Root();
  EXPECT_EQ(root[kChainRight].visits, 7);
  EXPECT_TRUE(root[kChainRight].expanded);
  EXPECT_EQ(root[kChainQuit].visits + root[kChainBack].visits, 0);
  // The first trace ended at the new child; the other 6 chose among its
  // actions.
  const std::vector<ActionStats> below =
      search_->ActionStatsAt({kChainRight}).value();
  int below_visits = 0, below_expanded = 0;
  for (const ActionStats& stats : below) {
    below_visits += stats.visits;
    below_expanded += stats.expanded;
  }
  EXPECT_EQ(below_visits, 6);
  EXPECT_EQ(below_expanded, 3);  // equal Q: the unvisited go first

  // A terminal child: the first forced trace adds it, the others end there.
  const size_t nodes = search_->node_count();
  ASSERT_TRUE(search_->SearchThrough(kChainQuit, 3, 1.0, kNeverStop).ok());
  root = Root();
  EXPECT_EQ(root[kChainQuit].visits, 3);
  EXPECT_EQ(search_->node_count(), nodes + 1);
  EXPECT_EQ(search_->root_visits(), 10);
  // Ordinary traces go on from the statistics the forced ones left.
  Run(5);
  EXPECT_EQ(search_->root_visits(), 15);
}

TEST_F(SearchOn, SearchThroughIsDeterministicAndChecksItsAction) {
  auto forced_tree = [this](uint64_t seed) {
    Start(ChainMdp(6), seed);
    EXPECT_TRUE(search_->SearchThrough(kChainBack, 40, 1.0, kNeverStop).ok());
    Run(20);
    return WholeTree(*search_);
  };
  const std::vector<ActionStats> a = forced_tree(3), b = forced_tree(3);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].visits, b[i].visits) << i;
    EXPECT_EQ(a[i].q, b[i].q) << i;
  }
  EXPECT_EQ(search_->SearchThrough(3, 1, 1.0, kNeverStop).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(search_->SearchThrough(-1, 1, 1.0, kNeverStop).status().code(),
            absl::StatusCode::kInvalidArgument);
  int calls = 0;
  absl::StatusOr<int> ran =
      search_->SearchThrough(kChainRight, 10, 1.0, [&] { return ++calls > 2; });
  ASSERT_TRUE(ran.ok());
  EXPECT_EQ(*ran, 2);
}

TEST(Mcts, NeedsAnEpisodeAndMatchingSizes) {
  ToyMdp mdp = ChainMdp(3);
  UniformEvaluator evaluator(1, 3);
  Mcts search({}, &mdp, &evaluator, 1);
  EXPECT_EQ(search.Search(1, 1.0, kNeverStop).status().code(),
            absl::StatusCode::kFailedPrecondition);
  UniformEvaluator wrong(1, 2);
  Mcts mismatched({}, &mdp, &wrong, 1);
  EXPECT_EQ(mismatched.StartEpisode(mdp.Save()).code(),
            absl::StatusCode::kInvalidArgument);
  MctsOptions bad;
  bad.temperature = 0.0;
  Mcts invalid(bad, &mdp, &evaluator, 1);
  EXPECT_EQ(invalid.StartEpisode(mdp.Save()).code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_FALSE(search.StartEpisode(Snapshot(1234, {0.0})).ok());
}

TEST_F(SearchOn, MemoryIsMeasuredPerNode) {
  Start(EndlessMdp(2));
  Run(1000);
  const double per_node =
      static_cast<double>(search_->MemoryBytes()) / search_->node_count();
  Run(9000);
  const double per_node_later =
      static_cast<double>(search_->MemoryBytes()) / search_->node_count();
  EXPECT_GT(per_node, 0.0);
  // Bounded: a node costs the same however large the tree grows (arena
  // slack aside).
  EXPECT_LT(per_node_later, 2.0 * per_node);
}

TEST(ExplorationSchedule, DecaysLinearlyThenHolds) {
  const ExplorationSchedule schedule{0.8, 0.05, 500};
  EXPECT_DOUBLE_EQ(schedule.At(0), 0.8);
  EXPECT_DOUBLE_EQ(schedule.At(250), 0.8 + (0.05 - 0.8) * 0.5);
  EXPECT_DOUBLE_EQ(schedule.At(500), 0.05);
  EXPECT_DOUBLE_EQ(schedule.At(100000), 0.05);
  for (int64_t t = 1; t <= 500; ++t)
    EXPECT_LT(schedule.At(t), schedule.At(t - 1));
  EXPECT_DOUBLE_EQ((ExplorationSchedule{2.0, 1.0, 0}.At(0)), 1.0);
  EXPECT_FALSE((ExplorationSchedule{-1.0, 1.0, 10}.Validate().ok()));
  EXPECT_FALSE((ExplorationSchedule{NAN, 1.0, 10}.Validate().ok()));
}

}  // namespace
}  // namespace ponder
