#include "agent/local_agent.h"

#include <memory>
#include <random>
#include <utility>

#include "absl/strings/str_cat.h"
#include "actor/episode_environments.h"
#include "actor/episode_player.h"
#include "common/clock.h"
#include "common/seed_mix.h"
#include "common/status_macros.h"
#include "envs/registry.h"
#include "experiment/paper_defaults.h"
#include "learner/replay_buffer.h"
#include "planning/planning_rule.h"
#include "planning/planning_rules.h"

namespace ponder {
namespace {

// Streams of MixSeed(options.seed, stream).
enum Stream : uint64_t { kNetwork, kSearch, kShuffle, kEpisodes };

absl::Status ValidateOptions(const LocalAgentOptions& options) {
  if (options.n_mcts < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("local agent: n_mcts must be >= 1, got ", options.n_mcts));
  }
  if (options.episodes < 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "local agent: episodes must be >= 0, got ", options.episodes));
  }
  return options.trainer.Validate();
}

}  // namespace

absl::StatusOr<std::vector<LocalEpisodeSummary>> RunLocalAgent(
    const LocalAgentOptions& options) {
  PONDER_RETURN_IF_ERROR(ValidateOptions(options));
  PONDER_ASSIGN_OR_RETURN(std::unique_ptr<Environment> env,
                          MakeEnvironment(options.env));
  NetworkOptions network_options = options.network;
  network_options.observation_size = env->observation_size();
  network_options.num_actions = env->num_actions();
  PONDER_ASSIGN_OR_RETURN(
      PolicyValueNetwork network,
      PolicyValueNetwork::Create(network_options,
                                 MixSeed(options.seed, kNetwork)));
  return TrainLocalAgent(options, &network);
}

absl::StatusOr<std::vector<LocalEpisodeSummary>> TrainLocalAgent(
    const LocalAgentOptions& options, PolicyValueNetwork* network) {
  PONDER_RETURN_IF_ERROR(ValidateOptions(options));
  PONDER_ASSIGN_OR_RETURN(EpisodeEnvironments envs,
                          MakeEpisodeEnvironments(options.env));
  if (network->observation_size() != envs.real->observation_size() ||
      network->num_actions() != envs.real->num_actions()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "local agent: the network is ", network->options().ShapeString(),
        " but ", options.env.name, " has ", envs.real->observation_size(),
        " observations and ", envs.real->num_actions(), " actions"));
  }
  EpisodePlayerOptions player_options;
  player_options.mcts = options.mcts;
  player_options.time_limit = envs.time_limit;
  if (options.exploration.has_value()) {
    player_options.exploration = *options.exploration;
  } else {
    PONDER_ASSIGN_OR_RETURN(player_options.exploration,
                            PaperExploration(options.env.name));
  }
  Trainer trainer(options.trainer, network);
  PONDER_ASSIGN_OR_RETURN(std::unique_ptr<PlanningRule> rule,
                          MakePlanningRule(options.planning, options.n_mcts,
                                           envs.real->num_actions()));
  EpisodePlayer player(player_options, envs.real.get(), envs.model.get(),
                       network, rule.get(), RealClock::Get(),
                       {.search = MixSeed(options.seed, kSearch),
                        .reset = MixSeed(options.seed, kEpisodes)});
  ReplayBuffer buffer(options.replay_capacity);
  std::mt19937_64 shuffle_rng(MixSeed(options.seed, kShuffle));

  std::vector<LocalEpisodeSummary> summaries;
  std::vector<Sample> episode_samples;
  for (int e = 0; e < options.episodes; ++e) {
    PONDER_ASSIGN_OR_RETURN(EpisodeResult episode,
                            player.Play([] { return false; }));
    const int length = static_cast<int>(episode.steps.size());
    summaries.push_back({e, episode.total_return, length});
    episode_samples.clear();
    for (StepRecord& step : episode.steps) {
      buffer.Add(step.sample);
      episode_samples.push_back(std::move(step.sample));
    }
    PONDER_RETURN_IF_ERROR(RunEpisodeTrainingPass(options.training, buffer,
                                                  episode_samples, &trainer,
                                                  &shuffle_rng)
                               .status());
  }
  return summaries;
}

}  // namespace ponder
