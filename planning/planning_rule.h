// How much to search before each real step, and what the step then trains.
//
// Before every real step the episode player hands its PlanningRule the
// step's search as a RootSearch. A rule runs traces in as many chunks as it
// likes, reading the root between them (visit counts, the returns its traces
// backed up, the visits reused from the previous step), and returns a
// StepPlan: the loss weights of the step's training sample and, for a rule
// that changes the search's own targets (Gumbel), the policy target and the
// action. The player counts the traces run; a rule must run at least one.
//
//   FixedRule rule(/*n_mcts=*/8);  // planning/fixed_rule.h
//   rule.StartEpisode(episode_seed);
//   PONDER_ASSIGN_OR_RETURN(StepPlan plan, rule.PlanStep(context, &search));
//   if (search.stopped()) ...  // the run is ending: the step is abandoned
//
// Rules keep state across steps and episodes (a running average, a pace);
// State() and Restore() carry it through a resume point, so a resumed run
// continues exactly. Randomness comes only from the seed of StartEpisode.
// Each rule registers its name, options and factory once
// (planning/rule_registration.h); the settings name it (planning_rules.h).
#ifndef PONDER_PLANNING_PLANNING_RULE_H_
#define PONDER_PLANNING_PLANNING_RULE_H_

#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "mcts/mcts.h"

namespace ponder {

struct StepContext {
  int64_t total_real_steps =
      0;                 // real steps taken before this one, all episodes
  int episode_step = 0;  // index of this step within its episode
};

// The search of one real step, as a rule drives and reads it.
class RootSearch {
 public:
  virtual ~RootSearch() = default;

  virtual int num_actions() const = 0;
  // Runs up to `n` new traces and returns how many ran: fewer only when the
  // run is stopping, and then stopped() is true and the rule should return.
  virtual absl::StatusOr<int> Run(int n) = 0;
  // The same, with the first action of every trace forced to `action`.
  virtual absl::StatusOr<int> RunThrough(int action, int n) = 0;
  virtual bool stopped() const = 0;

  // Traces run in this step so far, by Run and RunThrough.
  virtual int traces() const = 0;
  // The root's visits when the step began: the subtree kept from the last
  // step (0 at an episode's first step).
  virtual int reused_visits() const = 0;
  // Every root action's statistics now; visits include the reused ones.
  virtual std::vector<ActionStats> RootStats() const = 0;
  // The network's value of the root state.
  virtual float root_value() const = 0;
  // The search's running scale of root returns (mcts/mcts.h
  // ReturnNormalization::sigma): the unit its PUCT selection measures Q in.
  virtual double return_scale() const = 0;
  // The raw returns this step's traces backed up through the root, oldest
  // first.
  virtual absl::Span<const double> step_returns() const = 0;
};

// What a rule decided for its step beyond the traces it ran.
struct StepPlan {
  // Loss weights of the step's training sample: playout-cap randomisation
  // trains the policy only on its full searches.
  float policy_weight = 1.0f;
  float value_weight = 1.0f;
  // The policy target and action; empty and -1 mean the search's own
  // (the visit distribution, and an action sampled from it).
  std::vector<float> policy;
  int action = -1;
};

class PlanningRule {
 public:
  virtual ~PlanningRule() = default;

  // Restarts the rule's randomness for an episode; the player passes a seed
  // drawn from (run seed, actor, episode).
  virtual void StartEpisode(uint64_t seed) {}
  // Runs the step's traces through `search` and says what the step trains.
  virtual absl::StatusOr<StepPlan> PlanStep(const StepContext& context,
                                            RootSearch* search) = 0;

  // What the rule carries from one episode to the next, and its restore:
  // Restore(State()) on a fresh rule of the same options continues it.
  virtual std::vector<double> State() const { return {}; }
  virtual absl::Status Restore(absl::Span<const double> state) {
    return state.empty() ? absl::OkStatus()
                         : absl::InvalidArgumentError(
                               "planning: this rule keeps no state to restore");
  }
};

}  // namespace ponder

#endif  // PONDER_PLANNING_PLANNING_RULE_H_
