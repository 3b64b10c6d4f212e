// Plays one real episode with the search: plan, record the target, act.
//
// At every real step the player hands its PlanningRule the step's search
// (planning/mcts_root_search.h, with the exploration constant of the schedule
// at the total number of real steps so far); the rule runs the traces and
// returns a StepPlan. The player records the root targets as a Sample (the
// plan's policy target and loss weights if it gives them), samples the action
// from pi (or takes the plan's), steps the real environment and moves the
// tree root to the chosen child. The search keeps its return normalisation from
// one episode to the next, so keep one player per actor; a new process
// continues an earlier one's episodes by resuming at its PlayerResumePoint.
//
//   EpisodePlayer player(options, real, model, &network, &rule,
//                        RealClock::Get(), {.search = 1, .reset = 2});
//   PONDER_RETURN_IF_ERROR(player.Resume(point));  // optional, before Play
//   auto stop = [&] { return deadline.Passed(); };
//   PONDER_ASSIGN_OR_RETURN(EpisodeResult episode, player.Play(stop));
//   PlayerResumePoint next = player.resume_point();
#ifndef PONDER_ACTOR_EPISODE_PLAYER_H_
#define PONDER_ACTOR_EPISODE_PLAYER_H_

#include <cstdint>
#include <vector>

#include "absl/functional/function_ref.h"
#include "absl/status/statusor.h"
#include "budget/operation_counts.h"
#include "common/clock.h"
#include "common/sample.h"
#include "envs/environment.h"
#include "mcts/exploration.h"
#include "mcts/mcts.h"
#include "net/evaluator.h"
#include "planning/planning_rule.h"

namespace ponder {

struct EpisodePlayerOptions {
  MctsOptions mcts;
  ExplorationSchedule exploration;
  // Real steps after which the episode ends (the paper's agent-loop cap);
  // 0 means the real environment's own time_limit(). The real environment's
  // `truncated` flag also ends the episode.
  int time_limit = 0;
};

struct StepRecord {
  Sample sample;              // the real state's observation, pi and V_hat
  int action = 0;             // the action taken
  double reward = 0.0;        // the real reward received
  int traces = 0;             // traces the planning rule ran for this step
  double plan_seconds = 0.0;  // wall time in search, targets and re-rooting
  double act_seconds = 0.0;   // wall time in the real environment's step
  // The root's most visited action after the step's traces (visits include
  // the reused ones; the lowest on a tie), and whether `action` has that
  // many visits: what `ponder diagnose` compares the played action with.
  int most_visited = 0;
  bool action_most_visited = false;
  // The search's return normalisation during the step's traces, so that a
  // search from the same state can select as this one did.
  ReturnNormalization normalization;
};

struct EpisodeResult {
  std::vector<StepRecord> steps;
  double total_return = 0.0;
  // False if should_stop cut the episode short; such an episode does not
  // count as a finished one.
  bool finished = false;
  // Whether the environment ended it (StepResult::terminated: MountainCar's
  // goal, CartPole's fall), rather than the time limit or a stop.
  bool terminated = false;
  // The search's return normalisation and exploration constant at the
  // episode's last step, for diagnostics.
  ReturnNormalization normalization;
  double exploration_c = 0.0;
};

// The seeds of episode e: the real environment resets with reset + e, the
// search's RNG restarts from MixSeed(search, e) and the planning rule's from
// a stream of its own derived from `search` and e, so episode e plays the
// same whatever process played the episodes before it.
struct PlayerSeeds {
  uint64_t search = 0;
  uint64_t reset = 0;
};

// Where a player stands between episodes: all that carries over from one
// episode to the next besides the evaluator's weights.
struct PlayerResumePoint {
  int64_t next_episode = 0;      // episodes played, finished or cut short
  int64_t total_real_steps = 0;  // real steps in them; drives the decay of c
  OperationCounts counts;        // counts() after them
  ReturnNormalization normalization;   // the search's
  std::vector<double> planning_state;  // the planning rule's State()
};

class EpisodePlayer {
 public:
  // `real` is the world acted in; `model` a second instance of the same
  // environment with the same resolved options, for the search. The pointers
  // must outlive the player.
  EpisodePlayer(const EpisodePlayerOptions& options, Environment* real,
                Environment* model, Evaluator* evaluator, PlanningRule* rule,
                const Clock* clock, const PlayerSeeds& seeds);

  // Plays the next episode until it terminates or reaches the time limit.
  // `should_stop` is checked before every trace, so a deadline ends the
  // episode within one trace; the result then has finished = false and the
  // steps completed so far. Errors: invalid options, a planning rule that ran
  // no trace or planned a policy or action that does not fit the root, an
  // environment or search failure, or a model whose prediction differs from
  // the real step (search needs exact snapshots).
  absl::StatusOr<EpisodeResult> Play(absl::FunctionRef<bool()> should_stop);

  // Everything planned and acted, for the modeled clock: the search's counts
  // plus real steps and episodes started, since construction or on top of
  // the point resumed at.
  OperationCounts counts() const;

  // Where the player stands now; between episodes, a player of the same
  // options, seeds and evaluator weights Resume()d here plays the next
  // episodes exactly as this one would.
  PlayerResumePoint resume_point() const;
  // Continues from `point` instead of episode 0. Only before the first
  // Play (FailedPrecondition after); InvalidArgument for a negative episode
  // or step count, a normalisation that is not finite or has sigma <= 0, or
  // a planning state the rule refuses to Restore.
  absl::Status Resume(const PlayerResumePoint& point);

 private:
  // The real step must land where the tree's new root says it would.
  absl::Status CheckPrediction(const StepResult& step, int t);
  // Fills the record's sample and action from the search and `plan`.
  absl::Status ApplyPlan(StepPlan plan, int t, StepRecord* record);

  EpisodePlayerOptions options_;
  Environment* real_;
  PlanningRule* rule_;
  const Clock* clock_;
  PlayerSeeds seeds_;
  Mcts search_;
  int64_t next_episode_ = 0;
  int64_t total_real_steps_ = 0;
  OperationCounts resumed_counts_;  // the point's counts, if resumed
  OperationCounts acting_counts_;   // real_steps and episodes only
  std::vector<double> observation_scratch_;
};

}  // namespace ponder

#endif  // PONDER_ACTOR_EPISODE_PLAYER_H_
