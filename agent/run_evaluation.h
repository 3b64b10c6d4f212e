// Plays an ended run's network again, outside any budget: `ponder eval`.
//
//   PONDER_ASSIGN_OR_RETURN(
//       RunEvaluation evaluation,
//       EvaluateRun({.run_dir = "runs/cp8", .episodes = 20}));
//   printf("%g\n", evaluation.returns.mean);
//
// The network is the run's final checkpoint.bin or one of its intermediate
// checkpoints/t<S>.bin. With search (n_mcts >= 1) the actor's own player
// plays (actor/slot_player_factory.h) with the run's settings: its
// environment and time limit, its planning rule, its action choice (sampled
// from the search's pi unless the run had --argmax_actions), and the
// exploration constant held where the run's actors had decayed it to when
// the checkpoint was written (the exploration_c of the last episode the
// learner had received by then). With n_mcts = 0 the raw policy plays: the
// action of the largest prior (the lowest on a tie), no search, so that the
// figure says what the network learned, without the noise of sampling.
//
// Seeds: the episodes are those of an actor slot no run has
// (kEvaluationSlot), so episode e resets with
// SlotPlayerFactory::SlotSeeds(run config, kEvaluationSlot).reset + e, and
// both modes play the same K initial states (a paired comparison). A training
// slot s reset its episodes with SlotSeeds(run config, s).reset + 0, 1, ...;
// EvaluateRun checks that no training slot's range, bounded by the episodes
// the run can have started, meets the evaluation's, and refuses the run if
// one does. The same run, checkpoint and options give the same episodes.
#ifndef PONDER_AGENT_RUN_EVALUATION_H_
#define PONDER_AGENT_RUN_EVALUATION_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "actor/episode_player.h"
#include "envs/environment.h"
#include "experiment/sweep_report.h"
#include "net/network.h"
#include "settings/experiment_config.h"

namespace ponder {

// Far above any --actors: training slots are 0 .. actors - 1.
inline constexpr uint64_t kEvaluationSlot = uint64_t{1} << 59;

struct EvaluationOptions {
  std::string run_dir;
  // Empty or "final": the final network (checkpoint.bin). Otherwise an
  // intermediate checkpoint of the run: t<S>, t<S>.bin or
  // checkpoints/t<S>.bin.
  std::string checkpoint;
  int episodes = 10;  // >= 1
  // Traces per real step; unset: the run's n_mcts; 0: the raw policy.
  std::optional<int> n_mcts;
};

// What played, as eval.csv records it beside each episode.
struct EvaluationSettings {
  std::string checkpoint;      // "final" or t<S>
  std::string env;             // EnvConfig::Canonical()
  int n_mcts = 0;              // 0: the raw policy
  std::string planning;        // the rule; "none" for the raw policy
  std::string actions;         // "sample" (from pi) or "argmax"
  double exploration_c = 0.0;  // the search's constant; 0 without search
};

struct EvaluatedEpisode {
  int64_t episode = 0;  // 0-based
  uint64_t seed = 0;    // the real environment's reset seed
  double total_return = 0.0;
  int steps = 0;
  bool terminated = false;  // the environment ended it, not the time limit
  int64_t traces = 0;       // the search's, over the episode
  std::vector<int> actions;
  // With search, what the player recorded at each step (its targets, the
  // root's most visited action); empty for the raw policy.
  std::vector<StepRecord> step_records;
  // The environment's Diagnostics() after the reset and after each step
  // (steps + 1 entries; RaceCar: the car's pose and the ball); empty for an
  // environment that has none.
  std::vector<std::vector<NamedValue>> diagnostics;
};

struct RunEvaluation {
  EvaluationSettings settings;
  std::vector<EvaluatedEpisode> episodes;
  MeanAndError returns;  // over the episodes' total returns
};

// An ended run read, checked and set up to be played: what EvaluateRun
// plays, and what `ponder diagnose` (agent/run_diagnosis.h) searches with
// again.
struct LoadedEvaluation {
  // The run's settings but for what the evaluation holds fixed: n_mcts, and
  // the exploration constant (c_start = c_end, no decay).
  ExperimentConfig config;
  EvaluationSettings settings;
  int episodes = 0;
  PlayerSeeds seeds;                            // kEvaluationSlot's
  std::unique_ptr<PolicyValueNetwork> network;  // the checkpoint's weights
};

// Errors, each naming the run or the file: not a run directory, a run that
// has not ended (no summary.json), no such checkpoint (listing those there
// are), episodes < 1 or n_mcts < 0, a network or settings this build's
// environment does not fit (the observation and action sizes, the settings
// hash config.json recorded), seeds that would meet training's.
absl::StatusOr<LoadedEvaluation> LoadEvaluation(
    const EvaluationOptions& options);

// Plays the loaded run's episodes. Errors: any failure of the environment
// or the search.
absl::StatusOr<RunEvaluation> PlayEvaluation(LoadedEvaluation* loaded);

// LoadEvaluation, then PlayEvaluation.
absl::StatusOr<RunEvaluation> EvaluateRun(const EvaluationOptions& options);

}  // namespace ponder

#endif  // PONDER_AGENT_RUN_EVALUATION_H_
