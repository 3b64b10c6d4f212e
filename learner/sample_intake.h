// What a learner session takes in from its admitted actors: their samples,
// assembled into whole episodes and acknowledged, and their ledger reports,
// each charged to the budget; and the checks that drop a message that is
// well formed but cannot be true in this conversation (another run's, a
// ledger claiming more time than has passed, counts that go backwards or
// disagree with the samples).
//
//   SampleIntake intake(config, parts, state, run_id, ...);
//   absl::Status in_context = intake.CheckInContext(envelope, actor);
//   if (!in_context.ok()) intake.DropBadMessage(in_context);
//   else PONDER_RETURN_IF_ERROR(intake.OnSamples(peer, actor, batch));
//
// Finished episodes go to episodes.csv and the statistics; under the sync
// schedule each one is trained on at once (learner/learner_training.h).
#ifndef PONDER_LEARNER_SAMPLE_INTAKE_H_
#define PONDER_LEARNER_SAMPLE_INTAKE_H_

#include <cstdint>
#include <string>

#include "absl/status/status.h"
#include "settings/experiment_config.h"
#include "budget/budget_meter.h"
#include "common/rate_limited_log.h"
#include "learner/actor_outbox.h"
#include "learner/actor_roster.h"
#include "learner/episode_assembler.h"
#include "learner/learner_parts.h"
#include "learner/learner_training.h"
#include "learner/run_statistics.h"
#include "proto/ponder.pb.h"

namespace ponder {

class SampleIntake {
 public:
  // All must outlive it; `state` is the run's, as it changes. The intake is
  // what counts into `stats`.
  SampleIntake(const ExperimentConfig& config, const LearnerParts& parts,
               const proto::RunState& state, uint64_t run_id,
               BudgetMeter* budget, RunStatistics* stats,
               LearnerTraining* training, ActorOutbox* outbox);

  // The checks that need the conversation so far; `actor` is the sender's
  // slot, null for a peer that has not been admitted.
  absl::Status CheckInContext(const proto::Envelope& envelope,
                              const ActorEntry* actor) const;
  // Counts a message dropped for `why`, and logs it (rate limited: a peer
  // may flood them).
  void DropBadMessage(const absl::Status& why);

  // One SampleBatch part, acknowledged; once its episode is whole and its
  // claims hold, the episode is taken.
  absl::Status OnSamples(const std::string& peer, ActorEntry* actor,
                         const proto::SampleBatch& part);
  void OnLedgerReport(ActorEntry* actor, const proto::LedgerReport& report);

 private:
  absl::Status OnEpisode(ActorEntry* actor, const proto::SampleBatch& batch);
  bool running() const { return state_ == proto::RUN_STATE_RUNNING; }

  const ExperimentConfig& config_;
  const LearnerParts& parts_;
  const proto::RunState& state_;
  const uint64_t run_id_;
  BudgetMeter* budget_;
  RunStatistics* stats_;
  LearnerTraining* training_;
  ActorOutbox* outbox_;
  EpisodeAssembler assembler_;
  RateLimitedLog bad_message_log_;
  const double began_s_;  // learner wall clock at construction
};

}  // namespace ponder

#endif  // PONDER_LEARNER_SAMPLE_INTAKE_H_
