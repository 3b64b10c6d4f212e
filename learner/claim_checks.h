// Checks of what an admitted actor claims against what it claimed before:
// messages that parse and fit the environment (transport/validation.h) can
// still be impossible, and the modeled budget charges exactly these counts.
//
//   PONDER_RETURN_IF_ERROR(CheckBatchClaims(*actor, episode, config, steps));
#ifndef PONDER_LEARNER_CLAIM_CHECKS_H_
#define PONDER_LEARNER_CLAIM_CHECKS_H_

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "budget/operation_counts.h"
#include "settings/experiment_config.h"
#include "learner/actor_roster.h"
#include "proto/ponder.pb.h"
#include "settings/experiment_config.h"

namespace ponder {

// The most traces one real step may report: the planning rule's most
// (planning/planning_rules.h PlanningMaxTraces), and never below
// 4 * max(n_mcts, 16).
int MaxTracesPerStep(const ExperimentConfig& config);

// No count goes backwards from `before` to `after`; `what` names the
// message in the error.
absl::Status CheckCountsGrow(const OperationCounts& before,
                             const OperationCounts& after,
                             absl::string_view what);

// A ledger report's counts: no lower than the newest ones, and at most one
// episode of `episode_steps` steps beyond the slot's newest episode.
absl::Status CheckReportClaims(const ActorEntry& actor,
                               const OperationCounts& counts,
                               const ExperimentConfig& config,
                               int episode_steps);

// A whole episode's (all its parts') counts move on from the slot's
// previous episode by what its samples say: one real step per sample, at least
// the samples' traces and at most one cut step's more, at most one episode,
// nothing learned; they are no lower than the newest report's; and its resume
// point moves on by its samples with a finite return normalisation. No trace
// goes deeper than `episode_steps` (the environment's time limit).
absl::Status CheckBatchClaims(const ActorEntry& actor,
                              const proto::SampleBatch& batch,
                              const ExperimentConfig& config,
                              int episode_steps);

}  // namespace ponder

#endif  // PONDER_LEARNER_CLAIM_CHECKS_H_
