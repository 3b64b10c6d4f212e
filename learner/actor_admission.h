// Who may join a learner's run and what peers learn: a Hello is welcomed
// into a slot (learner/actor_roster.h) or refused with the reason; a Hello
// of another protocol version, and a replaced actor that speaks again, are
// refused too; a Ping is answered. Peers that are not authenticated (no
// CURVE) learn nothing of the run from a refusal: the log names the setting
// that differs. Once config.actors slots hold weights,
// the quorum is there and the budget starts (the session starts it, then
// AnnounceStart tells the actors).
//
//   ActorAdmission admission(config, parts, state, run_id, ...);
//   PONDER_RETURN_IF_ERROR(admission.OnHello(peer, hello));
//   if (admission.QuorumReached()) { /* start the budget */ }
#ifndef PONDER_LEARNER_ACTOR_ADMISSION_H_
#define PONDER_LEARNER_ACTOR_ADMISSION_H_

#include <cstdint>
#include <string>

#include "absl/status/status.h"
#include "budget/budget_meter.h"
#include "common/rate_limited_log.h"
#include "learner/actor_outbox.h"
#include "learner/actor_roster.h"
#include "learner/learner_parts.h"
#include "learner/learner_training.h"
#include "learner/run_statistics.h"
#include "proto/ponder.pb.h"
#include "settings/experiment_config.h"
#include "transport/socket.h"

namespace ponder {

class ActorAdmission {
 public:
  // All must outlive it; `state` is the run's, as it changes.
  ActorAdmission(const ExperimentConfig& config, const LearnerParts& parts,
                 const proto::RunState& state, uint64_t run_id,
                 const BudgetMeter& budget, ActorRoster* roster,
                 const RunStatistics& stats, LearnerTraining* training,
                 ActorOutbox* outbox);

  // A newcomer gets the Welcome, the weights and, if the run is past
  // waiting, Start or Stop; a repeated Hello only the Welcome again.
  absl::Status OnHello(const std::string& peer, const proto::Hello& hello);
  // `admitted`: whether the peer holds a slot.
  absl::Status OnPing(const std::string& peer, uint64_t nonce, bool admitted);
  // Answers a Hello of another protocol version with a Refusal, so that the
  // actor learns why instead of timing out.
  absl::Status RefuseOtherProtocol(const RawMessage& raw);
  // Welcomed once, its slot since given to a replacement (it fell silent
  // and was presumed dead): it must stop rather than wait for answers.
  absl::Status RefuseReplaced(const std::string& peer);

  // Whether config.actors slots' processes hold weights.
  bool QuorumReached() const;
  // The budget has started (`resumed`: gone on): Start to every slot whose
  // process has not departed.
  absl::Status AnnounceStart(bool resumed);

 private:
  proto::Envelope Start() const;
  proto::Envelope Pong(uint64_t nonce, bool reveal_state) const;
  bool running() const { return state_ == proto::RUN_STATE_RUNNING; }
  // What a peer is told of `refusal`: all of it if peers are authenticated,
  // else nothing about the run's settings.
  proto::Refusal Told(const proto::Refusal& refusal) const;

  const ExperimentConfig& config_;
  const LearnerParts& parts_;
  const proto::RunState& state_;
  const uint64_t run_id_;
  const BudgetMeter& budget_;
  ActorRoster* roster_;
  const RunStatistics& stats_;
  LearnerTraining* training_;
  ActorOutbox* outbox_;
  // Rate limited: a stranger may say Hello a million times.
  RateLimitedLog refusal_log_;
  RateLimitedLog other_protocol_log_;
};

}  // namespace ponder

#endif  // PONDER_LEARNER_ACTOR_ADMISSION_H_
