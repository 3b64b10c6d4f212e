// The episode player on toy MDPs and on CartPole with the real network.
#include "actor/episode_player.h"

#include <cmath>
#include <memory>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "actor/episode_environments.h"
#include "common/clock.h"
#include "envs/registry.h"
#include "experiment/paper_defaults.h"
#include "gtest/gtest.h"
#include "mcts/exploration.h"
#include "net/network.h"
#include "planning/fixed_rule.h"
#include "planning/planning_rule.h"
#include "planning/planning_rules.h"
#include "tests/testing/toy_mdp.h"

namespace ponder {
namespace {

constexpr auto kNeverStop = [] { return false; };

// Records what the player asked for, runs a fixed number of traces and
// plans what it was given.
class RecordingRule final : public PlanningRule {
 public:
  explicit RecordingRule(int traces, StepPlan plan = {})
      : traces_(traces), plan_(std::move(plan)) {}
  void StartEpisode(uint64_t seed) override { seeds.push_back(seed); }
  absl::StatusOr<StepPlan> PlanStep(const StepContext& context,
                                    RootSearch* search) override {
    contexts.push_back(context);
    reused.push_back(search->reused_visits());
    absl::StatusOr<int> ran = search->Run(traces_);
    if (!ran.ok()) return ran.status();
    return plan_;
  }
  std::vector<uint64_t> seeds;
  std::vector<StepContext> contexts;
  std::vector<int> reused;

 private:
  int traces_;
  StepPlan plan_;
};

EpisodePlayerOptions ToyOptions(int time_limit = 0) {
  EpisodePlayerOptions options;
  options.exploration = {1.0, 1.0, 0};
  options.time_limit = time_limit;
  return options;
}

// A player acting in `real` and planning in `model`, with uniform priors.
struct ToyPlayer {
  ToyPlayer(ToyMdp real_mdp, ToyMdp model_mdp, PlanningRule* rule,
            int time_limit = 0, uint64_t seed = 1)
      : real(std::move(real_mdp)),
        model(std::move(model_mdp)),
        evaluator(1, real.num_actions()),
        player(ToyOptions(time_limit), &real, &model, &evaluator, rule,
               RealClock::Get(), {.search = seed, .reset = 0}) {}
  absl::StatusOr<EpisodeResult> Play(
      absl::FunctionRef<bool()> should_stop = kNeverStop) {
    return player.Play(should_stop);
  }

  ToyMdp real;
  ToyMdp model;
  UniformEvaluator evaluator;
  EpisodePlayer player;
};

TEST(EpisodePlayer, PlaysAToyEpisodeToTheEnd) {
  FixedRule rule(60);
  ToyPlayer toy(ChainMdp(4), ChainMdp(4), &rule);
  absl::StatusOr<EpisodeResult> episode = toy.Play();
  ASSERT_TRUE(episode.ok()) << episode.status();
  EXPECT_TRUE(episode->finished);
  ASSERT_FALSE(episode->steps.empty());
  double total = 0.0;
  for (size_t t = 0; t < episode->steps.size(); ++t) {
    const StepRecord& step = episode->steps[t];
    total += step.reward;
    EXPECT_EQ(step.traces, 60);
    EXPECT_GE(step.plan_seconds, 0.0);
    EXPECT_GE(step.act_seconds, 0.0);
    ASSERT_EQ(step.sample.policy.size(), 3u);
    EXPECT_NEAR(std::accumulate(step.sample.policy.begin(),
                                step.sample.policy.end(), 0.0),
                1.0, 1e-6);
    EXPECT_GT(step.sample.policy[step.action], 0.0f);
    ASSERT_EQ(step.sample.observation.size(), 1u);
  }
  EXPECT_EQ(episode->steps[0].sample.observation[0], 0.0f);
  EXPECT_EQ(episode->total_return, total);
}

TEST(EpisodePlayer, AppliesTheTimeLimitItself) {
  FixedRule rule(4);
  ToyPlayer toy(EndlessMdp(2), EndlessMdp(2), &rule, 7);
  absl::StatusOr<EpisodeResult> episode = toy.Play();
  ASSERT_TRUE(episode.ok()) << episode.status();
  EXPECT_TRUE(episode->finished);
  EXPECT_EQ(episode->steps.size(), 7u);
}

TEST(EpisodePlayer, EndsOnTheRealEnvironmentsTruncation) {
  // The search's model has no limit, so deep traces never see it.
  FixedRule rule(30);
  ToyPlayer toy(ToyMdp({{{0, 1.0}, {0, 1.0}}}, /*time_limit=*/5), EndlessMdp(2),
                &rule);
  absl::StatusOr<EpisodeResult> episode = toy.Play();
  // The model pays 0 where the real world pays 1, but observations agree.
  ASSERT_TRUE(episode.ok()) << episode.status();
  EXPECT_EQ(episode->steps.size(), 5u);
  EXPECT_EQ(episode->total_return, 5.0);
}

TEST(EpisodePlayer, AsksTheBudgetWithTotalAndEpisodeSteps) {
  RecordingRule rule(3);
  ToyPlayer toy(EndlessMdp(2), EndlessMdp(2), &rule, 4);
  PlayerResumePoint point;
  point.total_real_steps = 100;
  ASSERT_TRUE(toy.player.Resume(point).ok());
  ASSERT_TRUE(toy.Play().ok());
  ASSERT_EQ(rule.contexts.size(), 4u);
  for (int t = 0; t < 4; ++t) {
    EXPECT_EQ(rule.contexts[t].episode_step, t);
    EXPECT_EQ(rule.contexts[t].total_real_steps, 100 + t);
  }
}

TEST(EpisodePlayer, TakesThePlansTargetsWeightsAndAction) {
  StepPlan plan;
  plan.policy = {0.25f, 0.75f};
  plan.action = 1;
  plan.policy_weight = 0.0f;
  plan.value_weight = 0.5f;
  RecordingRule rule(6, plan);
  ToyPlayer toy(EndlessMdp(2), EndlessMdp(2), &rule, 3);
  absl::StatusOr<EpisodeResult> episode = toy.Play();
  ASSERT_TRUE(episode.ok()) << episode.status();
  ASSERT_EQ(episode->steps.size(), 3u);
  for (const StepRecord& step : episode->steps) {
    EXPECT_EQ(step.sample.policy, plan.policy);
    EXPECT_EQ(step.action, 1);
    EXPECT_EQ(step.traces, 6);
    EXPECT_EQ(step.sample.policy_weight, 0.0f);
    EXPECT_EQ(step.sample.value_weight, 0.5f);
  }
  // The subtree of action 1 is kept from one step to the next: its root
  // counts the traces that went on below it (3 of 6, then 4 of 2 + 6).
  EXPECT_EQ(rule.reused, (std::vector<int>{0, 2, 3}));
}

TEST(EpisodePlayer, RefusesAPlanThatDoesNotFitTheRoot) {
  StepPlan short_policy;
  short_policy.policy = {1.0f};
  StepPlan not_a_distribution;
  not_a_distribution.policy = {0.5f, 0.6f};
  StepPlan out_of_range;
  out_of_range.action = 2;
  StepPlan negative_weight;
  negative_weight.value_weight = -1.0f;
  for (const StepPlan& plan :
       {short_policy, not_a_distribution, out_of_range, negative_weight}) {
    RecordingRule rule(4, plan);
    ToyPlayer toy(EndlessMdp(2), EndlessMdp(2), &rule, 3);
    EXPECT_EQ(toy.Play().status().code(), absl::StatusCode::kInvalidArgument);
  }
  // One trace expands one root action; the other was never tried.
  StepPlan untried;
  untried.action = 1;
  RecordingRule first(1, {});
  ToyPlayer probe(EndlessMdp(2), EndlessMdp(2), &first, 1);
  absl::StatusOr<EpisodeResult> probed = probe.Play();
  ASSERT_TRUE(probed.ok());
  untried.action = 1 - probed->steps[0].action;
  RecordingRule rule(1, untried);
  ToyPlayer toy(EndlessMdp(2), EndlessMdp(2), &rule, 1);
  EXPECT_EQ(toy.Play().status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(EpisodePlayer, GivesTheRuleOneSeedPerEpisode) {
  std::vector<std::vector<uint64_t>> seeds;
  for (uint64_t search_seed : {5, 5, 6}) {
    RecordingRule rule(2);
    ToyPlayer toy(EndlessMdp(2), EndlessMdp(2), &rule, 2, search_seed);
    ASSERT_TRUE(toy.Play().ok());
    ASSERT_TRUE(toy.Play().ok());
    seeds.push_back(rule.seeds);
  }
  ASSERT_EQ(seeds[0].size(), 2u);
  EXPECT_NE(seeds[0][0], seeds[0][1]);
  EXPECT_EQ(seeds[0], seeds[1]);
  EXPECT_NE(seeds[0], seeds[2]);
}

TEST(EpisodePlayer, StopsMidSearchWhenTold) {
  FixedRule rule(10);
  ToyPlayer toy(EndlessMdp(2), EndlessMdp(2), &rule, 50);
  int calls = 0;
  absl::StatusOr<EpisodeResult> episode =
      toy.Play([&] { return ++calls > 25; });
  ASSERT_TRUE(episode.ok()) << episode.status();
  EXPECT_FALSE(episode->finished);
  EXPECT_EQ(episode->steps.size(), 2u);  // the third step's search was cut
}

TEST(EpisodePlayer, RefusesARuleOfNoTraces) {
  FixedRule rule(0);
  ToyPlayer toy(EndlessMdp(2), EndlessMdp(2), &rule, 5);
  EXPECT_EQ(toy.Play().status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(EpisodePlayer, DetectsAModelThatDisagreesWithTheWorld) {
  FixedRule rule(200);
  ToyPlayer toy(ChainMdp(4),
                ToyMdp({{{-1, 0.0}, {0, 0.0}, {3, 0.0}},  // "right" jumps ahead
                        {{-1, 0.0}, {0, 0.0}, {2, 0.0}},
                        {{-1, 0.0}, {0, 0.0}, {3, 0.0}},
                        {{-1, 0.0}, {0, 0.0}, {-1, 1.0}}}),
                &rule);
  EXPECT_EQ(toy.Play().status().code(), absl::StatusCode::kInternal);
}

TEST(EpisodePlayer, SameSeedsSameEpisode) {
  std::vector<std::vector<int>> actions(2);
  for (int run = 0; run < 2; ++run) {
    FixedRule rule(20);
    ToyPlayer toy(ChainMdp(6), ChainMdp(6), &rule, /*time_limit=*/30,
                  /*seed=*/5);
    for (int episode = 0; episode < 3; ++episode) {
      absl::StatusOr<EpisodeResult> result = toy.Play();
      ASSERT_TRUE(result.ok());
      for (const StepRecord& step : result->steps) {
        actions[run].push_back(step.action);
      }
    }
  }
  EXPECT_EQ(actions[0], actions[1]);
}

TEST(EpisodePlayer, PlaysCartPoleWithTheNetwork) {
  absl::StatusOr<EpisodeEnvironments> envs =
      MakeEpisodeEnvironments({"cartpole", {}});
  ASSERT_TRUE(envs.ok()) << envs.status();
  EXPECT_EQ(envs->time_limit, 200);
  absl::StatusOr<PolicyValueNetwork> network =
      PolicyValueNetwork::Create({.observation_size = 4, .num_actions = 2}, 1);
  ASSERT_TRUE(network.ok());
  FixedRule rule(8);
  EpisodePlayerOptions options;
  options.exploration = {0.8, 0.05, 500};
  options.time_limit = envs->time_limit;
  EpisodePlayer player(options, envs->real.get(), envs->model.get(), &*network,
                       &rule, RealClock::Get(), {.search = 1, .reset = 0});
  for (int e = 0; e < 3; ++e) {
    absl::StatusOr<EpisodeResult> episode = player.Play(kNeverStop);
    ASSERT_TRUE(episode.ok()) << episode.status();
    EXPECT_TRUE(episode->finished);
    EXPECT_LE(episode->steps.size(), 200u);
    EXPECT_EQ(episode->total_return, episode->steps.size());  // +1 per step
    EXPECT_EQ(episode->steps[0].sample.observation.size(), 4u);
  }
}

// The real environment and the search's model must agree step for step on
// every task, or the player reports the divergence as an error.
TEST(EpisodePlayer, PlaysEveryRegisteredEnvironment) {
  for (const std::string& name : EnvironmentNames()) {
    SCOPED_TRACE(name);
    absl::StatusOr<EpisodeEnvironments> envs =
        MakeEpisodeEnvironments({name, {}});
    ASSERT_TRUE(envs.ok()) << envs.status();
    UniformEvaluator evaluator(envs->real->observation_size(),
                               envs->real->num_actions());
    FixedRule rule(4);
    EpisodePlayerOptions options;
    options.exploration = PaperExploration(name).value();
    options.time_limit = envs->time_limit;
    EpisodePlayer player(options, envs->real.get(), envs->model.get(),
                         &evaluator, &rule, RealClock::Get(),
                         {.search = 1, .reset = 3});
    absl::StatusOr<EpisodeResult> episode = player.Play(kNeverStop);
    ASSERT_TRUE(episode.ok()) << episode.status();
    EXPECT_TRUE(episode->finished);
    EXPECT_LE(static_cast<int>(episode->steps.size()), envs->time_limit);
  }
}

// A CartPole player with a fixed network, as one actor process would make
// it; each instance has its own environments and network, like a process.
struct CartPolePlayer {
  explicit CartPolePlayer(const PlanningOptions& planning = {})
      : envs(MakeEpisodeEnvironments({"cartpole", {}}).value()),
        network(PolicyValueNetwork::Create(
                    {.observation_size = 4, .num_actions = 2}, 7)
                    .value()),
        rule(MakePlanningRule(planning, 12, 2).value()),
        player(Options(), envs.real.get(), envs.model.get(), &network,
               rule.get(), RealClock::Get(), {.search = 11, .reset = 23}) {}
  static EpisodePlayerOptions Options() {
    EpisodePlayerOptions options;
    options.exploration = {0.8, 0.05, 300};  // decays over the episodes
    options.time_limit = 60;
    return options;
  }

  EpisodeEnvironments envs;
  PolicyValueNetwork network;
  std::unique_ptr<PlanningRule> rule;
  EpisodePlayer player;
};

// What an episode leaves for the learner, minus the wall times.
struct Played {
  std::vector<std::vector<float>> observations, policies;
  std::vector<float> values;
  std::vector<int> actions, traces;
  std::vector<double> rewards;
  bool finished = false;
  double nu = 0.0, eta = 0.0, sigma = 0.0, exploration_c = 0.0;
  OperationCounts counts;
  bool operator==(const Played&) const = default;
};

Played Record(const EpisodeResult& result, const EpisodePlayer& player) {
  Played played;
  for (const StepRecord& step : result.steps) {
    played.observations.push_back(step.sample.observation);
    played.policies.push_back(step.sample.policy);
    played.values.push_back(step.sample.value);
    played.actions.push_back(step.action);
    played.traces.push_back(step.traces);
    played.rewards.push_back(step.reward);
  }
  played.finished = result.finished;
  played.nu = result.normalization.nu;
  played.eta = result.normalization.eta;
  played.sigma = result.normalization.sigma;
  played.exploration_c = result.exploration_c;
  played.counts = player.counts();
  return played;
}

std::vector<Played> PlayEpisodes(EpisodePlayer& player, int episodes) {
  std::vector<Played> played;
  for (int e = 0; e < episodes; ++e) {
    absl::StatusOr<EpisodeResult> result = player.Play(kNeverStop);
    EXPECT_TRUE(result.ok()) << result.status();
    if (!result.ok()) break;
    played.push_back(Record(*result, player));
  }
  return played;
}

TEST(EpisodePlayer, ResumePointSaysWhereThePlayerStands) {
  CartPolePlayer cartpole;
  EpisodePlayer& player = cartpole.player;
  EXPECT_EQ(player.resume_point().next_episode, 0);
  int64_t steps = 0;
  for (int e = 0; e < 2; ++e) {
    absl::StatusOr<EpisodeResult> result = player.Play(kNeverStop);
    ASSERT_TRUE(result.ok()) << result.status();
    steps += static_cast<int64_t>(result->steps.size());
    const PlayerResumePoint point = player.resume_point();
    EXPECT_EQ(point.next_episode, e + 1);
    EXPECT_EQ(point.total_real_steps, steps);
    EXPECT_EQ(point.counts, player.counts());
    EXPECT_EQ(point.normalization.nu, result->normalization.nu);
    EXPECT_EQ(point.normalization.eta, result->normalization.eta);
    EXPECT_EQ(point.normalization.sigma, result->normalization.sigma);
  }
}

// The key property for resuming a run: a new process's player, resumed at
// the point where another stopped after episode k, plays episodes k.. as the
// first player did, to the bit, and counts on from its counts.
TEST(EpisodePlayer, ResumedPlayerPlaysOnExactlyAsTheOriginal) {
  constexpr int kBefore = 3, kAfter = 3;
  CartPolePlayer original;
  ASSERT_EQ(PlayEpisodes(original.player, kBefore).size(), kBefore);
  const PlayerResumePoint point = original.player.resume_point();
  const std::vector<Played> expected = PlayEpisodes(original.player, kAfter);

  CartPolePlayer resumed;
  ASSERT_TRUE(resumed.player.Resume(point).ok());
  EXPECT_EQ(resumed.player.counts(), point.counts);
  const std::vector<Played> replayed = PlayEpisodes(resumed.player, kAfter);
  ASSERT_EQ(replayed.size(), expected.size());
  for (int e = 0; e < kAfter; ++e) {
    SCOPED_TRACE(kBefore + e);
    EXPECT_EQ(replayed[e], expected[e]);
  }
  EXPECT_EQ(resumed.player.resume_point().total_real_steps,
            original.player.resume_point().total_real_steps);

  // Each part of the point matters: without the normalisation, or from
  // episode 0, the same weights play other episodes.
  PlayerResumePoint no_normalization = point;
  no_normalization.normalization = ReturnNormalization();
  CartPolePlayer forgetful;
  ASSERT_TRUE(forgetful.player.Resume(no_normalization).ok());
  EXPECT_NE(PlayEpisodes(forgetful.player, kAfter), expected);
  CartPolePlayer fresh;
  EXPECT_NE(PlayEpisodes(fresh.player, kAfter), expected);
}

// A rule that keeps state (the paper rule's running variance) continues
// from the resume point's planning_state as if never stopped.
TEST(EpisodePlayer, ResumedPlayerContinuesItsPlanningRuleExactly) {
  constexpr int kBefore = 2, kAfter = 2;
  PlanningOptions paper;
  paper.rule = "paper";
  CartPolePlayer original(paper);
  ASSERT_EQ(PlayEpisodes(original.player, kBefore).size(), kBefore);
  const PlayerResumePoint point = original.player.resume_point();
  ASSERT_EQ(point.planning_state.size(), 2u);
  EXPECT_EQ(point.planning_state[1], point.total_real_steps);
  const std::vector<Played> expected = PlayEpisodes(original.player, kAfter);

  CartPolePlayer resumed(paper);
  ASSERT_TRUE(resumed.player.Resume(point).ok());
  EXPECT_EQ(PlayEpisodes(resumed.player, kAfter), expected);

  // Without the rule's state the same episodes get other budgets.
  PlayerResumePoint stateless = point;
  stateless.planning_state.clear();
  CartPolePlayer forgetful(paper);
  ASSERT_FALSE(forgetful.player.Resume(stateless).ok());
  stateless.planning_state = {1.0, 0.0};
  ASSERT_TRUE(forgetful.player.Resume(stateless).ok());
  EXPECT_NE(PlayEpisodes(forgetful.player, kAfter), expected);
  // A fixed rule keeps no state and refuses one.
  CartPolePlayer fixed;
  EXPECT_EQ(fixed.player.Resume(point).code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(EpisodePlayer, ResumeRefusesBadPointsAndUsedPlayers) {
  CartPolePlayer cartpole;
  EpisodePlayer& player = cartpole.player;
  PlayerResumePoint point;
  point.next_episode = -1;
  EXPECT_EQ(player.Resume(point).code(), absl::StatusCode::kInvalidArgument);
  point.next_episode = 0;
  point.total_real_steps = -5;
  EXPECT_EQ(player.Resume(point).code(), absl::StatusCode::kInvalidArgument);
  point.total_real_steps = 0;
  point.normalization.sigma = 0.0;
  EXPECT_EQ(player.Resume(point).code(), absl::StatusCode::kInvalidArgument);
  point.normalization.sigma = 1.0;
  point.normalization.nu = std::nan("");
  EXPECT_EQ(player.Resume(point).code(), absl::StatusCode::kInvalidArgument);
  ASSERT_TRUE(player.Play(kNeverStop).ok());
  EXPECT_EQ(player.Resume({}).code(), absl::StatusCode::kFailedPrecondition);
}

TEST(EpisodeEnvironments, UnknownEnvironmentIsAnError) {
  EXPECT_FALSE(MakeEpisodeEnvironments({"pong", {}}).ok());
  EXPECT_FALSE(
      MakeEpisodeEnvironments({"cartpole", {{"time_limit", "-3"}}}).ok());
}

}  // namespace
}  // namespace ponder
