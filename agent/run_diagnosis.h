// `ponder diagnose`: why a planning rule wins or loses, step by step. Plays
// an ended run's network as `ponder eval` does with the run's search
// (agent/run_evaluation.h: the same episodes, seeds, rule and exploration
// constant), then replays each episode and holds every real step's search
// against a long reference search from the same state.
//
//   PONDER_ASSIGN_OR_RETURN(
//       RunDiagnosis diagnosis,
//       DiagnoseRun({.run_dir = "runs/cp8", .episodes = 5,
//                    .reference_traces = 512}));
//   for (const StepDiagnosis& step : diagnosis.steps) ...
//
// The reference search at a step is a fresh tree (nothing reused) rooted at
// a snapshot of the real state, in a model environment of its own: the
// fixed rule's K traces in one search, with the run's network, the
// evaluation's exploration constant and the return normalisation the played
// search had at that step, seeded from (episode, step). Values are raw
// returns from the state (undiscounted, not normalised): the network is
// trained on them, V_hat and the reference's root value are means of them.
// The same run and options give the same diagnosis.
#ifndef PONDER_AGENT_RUN_DIAGNOSIS_H_
#define PONDER_AGENT_RUN_DIAGNOSIS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "agent/run_evaluation.h"

namespace ponder {

struct DiagnosisOptions {
  std::string run_dir;
  std::string checkpoint;      // as EvaluationOptions::checkpoint
  int episodes = 5;            // >= 1
  int reference_traces = 512;  // K, >= 1
};

// One real step of a played episode. Distributions are over the actions;
// entropies in nats, within [0, ln |A|]; total variation distances
// (half the L1 distance) within [0, 1]. Argmaxes take the lowest action on
// a tie.
struct StepDiagnosis {
  int64_t episode = 0;
  int step = 0;    // within the episode, from 0
  int traces = 0;  // the played rule's at this step
  // The step's loss weights (pcr trains no policy on its cheap searches).
  double policy_weight = 1.0;
  double value_weight = 1.0;
  double prior_entropy = 0.0;      // the network's prior at the state
  double target_entropy = 0.0;     // the step's policy target (trained)
  double reference_entropy = 0.0;  // the reference's visit distribution
  double value_net = 0.0;          // the network's value of the state
  // The step's value target as the actor ships it: V_hat, or G_t under
  // --value_target=return, clamped into the value bounds.
  double value_target = 0.0;
  double value_reference = 0.0;  // the reference's V_hat: its traces' mean
  int action = 0;                // played
  int most_visited = 0;          // the played search's root
  bool action_is_most_visited = false;  // a tie counts
  int reference_best = 0;               // argmax of the reference visits
  bool target_best_agrees = false;      // argmax target == reference_best
  double target_tv = 0.0;               // TV(policy target, reference visits)
  double prior_tv = 0.0;                // TV(prior, reference visits)
};

struct RunDiagnosis {
  EvaluationSettings settings;  // what played, as `ponder eval` says it
  int episodes = 0;
  int reference_traces = 0;
  std::vector<StepDiagnosis> steps;  // by episode, then step
};

// Errors: episodes < 1 or reference_traces < 1 (InvalidArgument), and
// LoadEvaluation's and PlayEvaluation's (not a run directory, not ended, no
// such checkpoint, ...), each naming the problem; Internal if a replay does
// not land where the played episode went.
absl::StatusOr<RunDiagnosis> DiagnoseRun(const DiagnosisOptions& options);

}  // namespace ponder

#endif  // PONDER_AGENT_RUN_DIAGNOSIS_H_
