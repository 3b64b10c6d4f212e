// One agent in one process, no sockets: the paper's loop end to end.
//
// Plays `episodes` episodes with the search and the network, stores every
// step's (observation, pi, V_hat) in a FIFO replay buffer and runs the
// original's training pass after each episode. The distributed system splits
// the same parts over processes; this loop lets tests and benchmarks run them
// directly.
//
//   LocalAgentOptions options;
//   options.env = {"cartpole", {}};
//   PONDER_ASSIGN_OR_RETURN(std::vector<LocalEpisodeSummary> episodes,
//                           RunLocalAgent(options));
#ifndef PONDER_AGENT_LOCAL_AGENT_H_
#define PONDER_AGENT_LOCAL_AGENT_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "common/env_config.h"
#include "learner/training_pass.h"
#include "mcts/exploration.h"
#include "mcts/mcts.h"
#include "net/network.h"
#include "net/trainer.h"
#include "planning/planning_options.h"

namespace ponder {

struct LocalAgentOptions {
  EnvConfig env;                  // required, e.g. {"cartpole", {}}
  int n_mcts = 8;                 // traces per real step; >= 1
  PlanningOptions planning;       // the rule; n_mcts is its target mean
  int episodes = 50;              // episodes to play; >= 0
  uint64_t seed = 1;              // network, search, resets and shuffles
  size_t replay_capacity = 5000;  // the paper's FIFO
  // Hidden sizes; observation_size and num_actions are taken from the env.
  NetworkOptions network;
  TrainerOptions trainer;
  TrainingPassOptions training;
  MctsOptions mcts;
  // Defaults to PaperExploration(env.name) (experiment/paper_defaults.h).
  std::optional<ExplorationSchedule> exploration;
};

struct LocalEpisodeSummary {
  int episode = 0;  // 0-based
  double total_return = 0.0;
  int length = 0;  // real steps
};

// Errors: invalid options (naming them), or any failure of the parts.
absl::StatusOr<std::vector<LocalEpisodeSummary>> RunLocalAgent(
    const LocalAgentOptions& options);

// The same loop training a given network (its sizes must match the
// environment; options.network is then unused), e.g. to benchmark the search
// with weights that play long episodes.
absl::StatusOr<std::vector<LocalEpisodeSummary>> TrainLocalAgent(
    const LocalAgentOptions& options, PolicyValueNetwork* network);

}  // namespace ponder

#endif  // PONDER_AGENT_LOCAL_AGENT_H_
