// An episode's training targets before they are shipped: what the search's
// value targets say against the returns the episode really got (the
// per-episode diagnostics in episodes.csv, docs/run_directory.md), and the
// Monte Carlo alternative to them (--value_target=return).
//
//   EpisodeDiagnostics d = DiagnoseEpisode(result.steps);
//   // d.value_bias > 0: the search promised more than the episode delivered
//   if (config.value_target == ValueTarget::kReturn) {
//     UseReturnsAsValueTargets(&result.steps);
//   }
//   const int clamped = ClampValueTargets(shape.value, &result.steps);
#ifndef PONDER_ACTOR_EPISODE_TARGETS_H_
#define PONDER_ACTOR_EPISODE_TARGETS_H_

#include <vector>

#include "actor/episode_player.h"
#include "envs/environment.h"

namespace ponder {

struct EpisodeDiagnostics {
  // Means over the steps of V_hat(s_t) - G_t and |V_hat(s_t) - G_t|, with
  // G_t the undiscounted return from step t to the episode's end (the
  // paper's gamma = 1), so an episode cut by the time limit shows how far
  // the search's values are from what the agent really got.
  double value_bias = 0.0;
  double value_abs_error = 0.0;
  // Mean entropy (nats) of the policy targets pi over the steps.
  double policy_entropy = 0.0;
};

EpisodeDiagnostics DiagnoseEpisode(const std::vector<StepRecord>& steps);

// Sets each step's value target to G_t = r_t + r_{t+1} + ... (the paper's
// gamma = 1). Meant for finished episodes: a cut one has no true return.
void UseReturnsAsValueTargets(std::vector<StepRecord>* steps);

// Clamps each step's value target into `bounds` (as a float, never past
// them) and returns how many it moved. The learner refuses a batch holding a
// value outside its bound (transport/wire_shape.h) and the search's values
// can drift past it with gamma = 1, so an honest episode would be lost
// whole. A NaN target stays NaN, for the learner to refuse.
int ClampValueTargets(const Interval& bounds, std::vector<StepRecord>* steps);

}  // namespace ponder

#endif  // PONDER_ACTOR_EPISODE_TARGETS_H_
