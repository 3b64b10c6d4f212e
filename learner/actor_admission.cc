#include "learner/actor_admission.h"

#include <optional>

#include "absl/strings/str_cat.h"
#include "common/log.h"
#include "common/status_macros.h"
#include "learner/learner_messages.h"
#include "transport/protocol_names.h"

namespace ponder {
ActorAdmission::ActorAdmission(const ExperimentConfig& config,
                               const LearnerParts& parts,
                               const proto::RunState& state, uint64_t run_id,
                               const BudgetMeter& budget, ActorRoster* roster,
                               const RunStatistics& stats,
                               LearnerTraining* training, ActorOutbox* outbox)
    : config_(config),
      parts_(parts),
      state_(state),
      run_id_(run_id),
      budget_(budget),
      roster_(roster),
      stats_(stats),
      training_(training),
      outbox_(outbox),
      refusal_log_(parts.clock),
      other_protocol_log_(parts.clock) {}

proto::Refusal ActorAdmission::Told(const proto::Refusal& refusal) const {
  if (parts_.peers_authenticated) return refusal;
  // A stranger must not learn the run's settings one Hello at a time from
  // which one differs: it hears that they differ, the log says which.
  proto::Refusal told;
  if (refusal.setting() == kSlotsTakenSetting) {
    told.set_setting(kSlotsTakenSetting);
    told.set_reason("every actor slot is held");
  } else {
    told.set_reason(
        "the actor's settings differ from the learner's; the learner's log "
        "names the first that differs");
  }
  return told;
}

proto::Envelope ActorAdmission::Start() const { return StartMessage(budget_); }

proto::Envelope ActorAdmission::Pong(uint64_t nonce, bool reveal_state) const {
  proto::Pong pong;
  pong.set_nonce(nonce);
  // A stranger learns that the learner is alive, nothing more.
  if (!reveal_state) return PongMessage(pong);
  pong.set_state(state_);
  pong.set_actors_joined(roster_->size());
  pong.set_actors_expected(config_.actors);
  pong.set_time_s(budget_.Used());
  pong.set_budget_s(config_.budget_seconds);
  pong.set_weights_version(training_->weights_version());
  pong.set_episodes(stats_.episodes());
  return PongMessage(pong);
}

absl::Status ActorAdmission::OnHello(const std::string& peer,
                                     const proto::Hello& hello) {
  ActorRoster::Admission admission =
      roster_->Admit(peer, hello, parts_.clock->WallSeconds());
  if (admission.refusal.has_value()) {
    // Rate limited: a stranger may say Hello a million times.
    refusal_log_.Record(kLearnerLog,
                        absl::StrCat("refused ", hello.actor_name(), ": ",
                                     admission.refusal->reason()));
    return outbox_->SendTo(peer, RefusalMessage(Told(*admission.refusal)));
  }
  ActorEntry* actor = admission.actor;
  const proto::Envelope welcome = WelcomeMessage(
      *actor, parts_.training->schedule(), parts_.shape, run_id_);
  // A repeated Hello gets the Welcome again and nothing else: the weights
  // go only after the previous ones were acknowledged.
  if (!admission.is_new) return outbox_->SendTo(peer, welcome);
  Log(kLearnerLog,
      absl::StrCat(
          admission.replacement ? "a replacement took " : "welcomed ",
          hello.actor_name(), " as ", actor->name,
          admission.replacement
              ? absl::StrCat(" (process ", actor->processes, " of the slot)")
              : ""));
  PONDER_RETURN_IF_ERROR(outbox_->SendTo(peer, welcome));
  PONDER_RETURN_IF_ERROR(training_->SendWeights(peer, actor));
  if (running()) PONDER_RETURN_IF_ERROR(outbox_->SendTo(peer, Start()));
  if (state_ == proto::RUN_STATE_FINISHING) {
    PONDER_RETURN_IF_ERROR(
        outbox_->SendTo(peer, StopMessage("the run is ending")));
  }
  return absl::OkStatus();
}

absl::Status ActorAdmission::OnPing(const std::string& peer, uint64_t nonce,
                                    bool admitted) {
  return outbox_->SendTo(peer,
                         Pong(nonce, admitted || parts_.peers_authenticated));
}

absl::Status ActorAdmission::RefuseOtherProtocol(const RawMessage& raw) {
  std::optional<proto::Envelope> refusal = OtherProtocolRefusal(raw);
  if (!refusal.has_value()) return absl::OkStatus();
  other_protocol_log_.Record(
      kLearnerLog,
      absl::StrCat("refused a peer: ", refusal->refusal().reason()));
  return outbox_->SendTo(raw.peer, *refusal);
}

absl::Status ActorAdmission::RefuseReplaced(const std::string& peer) {
  refusal_log_.Record(kLearnerLog, "refused a replaced actor that spoke again");
  proto::Refusal refusal;
  refusal.set_reason(
      "this actor fell silent and its slot was given to a replacement");
  return outbox_->SendTo(peer, RefusalMessage(refusal));
}

bool ActorAdmission::QuorumReached() const {
  return roster_->ready() >= config_.actors;
}

absl::Status ActorAdmission::AnnounceStart(bool resumed) {
  Log(kLearnerLog, absl::StrCat("all actors hold weights: the budget ",
                                resumed ? "goes on" : "starts"));
  const proto::Envelope start = Start();
  for (const ActorEntry& slot : roster_->slots()) {
    if (!slot.departed)
      PONDER_RETURN_IF_ERROR(outbox_->SendTo(slot.peer, start));
  }
  return absl::OkStatus();
}

}  // namespace ponder
