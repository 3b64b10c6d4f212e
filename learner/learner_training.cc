#include "learner/learner_training.h"

#include "common/status_macros.h"
#include "learner/learner_messages.h"
#include "rundir/records.h"

namespace ponder {

LearnerTraining::LearnerTraining(
    const ExperimentConfig& config, const LearnerOptions& options,
    const LearnerParts& parts, const proto::RunState& state, TimeLedger* ledger,
    BudgetMeter* budget, ActorRoster* roster, const RunStatistics& stats,
    ActorOutbox* outbox)
    : config_(config),
      options_(options),
      parts_(parts),
      state_(state),
      ledger_(ledger),
      budget_(budget),
      roster_(roster),
      stats_(stats),
      outbox_(outbox),
      weights_message_(
          WeightsMessage(parts.training->parameters(), weights_version_)) {}

void LearnerTraining::Restore(uint64_t weights_version) {
  weights_version_ = weights_version;
  weights_message_ =
      WeightsMessage(parts_.training->parameters(), weights_version_);
}

absl::Status LearnerTraining::OnWeightsAck(const std::string& peer,
                                           ActorEntry* actor,
                                           uint64_t version) {
  roster_->AcknowledgeWeights(actor, version);
  return SendWeights(peer, actor);
}

absl::Status LearnerTraining::SendWeights(const std::string& peer,
                                          ActorEntry* actor) {
  if (!roster_->TakeWeightsTurn(actor, weights_version_)) {
    return absl::OkStatus();
  }
  return outbox_->SendTo(peer, weights_message_);
}

absl::Status LearnerTraining::Publish() {
  ++weights_version_;
  {
    LedgerScope scope(ledger_, TimeCategory::kMessaging);
    weights_message_ =
        WeightsMessage(parts_.training->parameters(), weights_version_);
    for (const ActorEntry& slot : roster_->slots()) {
      PONDER_RETURN_IF_ERROR(SendWeights(slot.peer, roster_->Find(slot.peer)));
    }
  }
  const LossMeans losses = parts_.training->TakeLossesSincePublish();
  LearnerRow row;
  row.time_s = budget_->Used();
  row.updates = parts_.training->updates();
  row.loss = losses.Mean(losses.loss);
  row.value_loss = losses.Mean(losses.value_loss);
  row.policy_loss = losses.Mean(losses.policy_loss);
  row.buffer_size = static_cast<int64_t>(parts_.training->buffer().size());
  row.weights_version = weights_version_;
  row.samples_received = stats_.samples_received();
  row.samples_dropped = stats_.samples_dropped();
  parts_.writer->AppendLearner(row);
  return absl::OkStatus();
}

void LearnerTraining::ChargeTraining() {
  budget_->ChargeLearner(parts_.training->counts());
}

absl::Status LearnerTraining::TrainOnEpisode() {
  {
    LedgerScope scope(ledger_, TimeCategory::kLearn);
    PONDER_RETURN_IF_ERROR(parts_.training->TrainOnEpisode());
  }
  ChargeTraining();
  return Publish();
}

absl::Status LearnerTraining::TrainAsync() {
  LedgerScope scope(ledger_, TimeCategory::kLearn);
  for (int i = 0; i < options_.updates_per_poll && running() &&
                  parts_.training->AsyncWorkDue();
       ++i) {
    PONDER_RETURN_IF_ERROR(parts_.training->Step(/*first_of_call=*/i == 0));
    ChargeTraining();
    if (parts_.training->PublishDue()) PONDER_RETURN_IF_ERROR(Publish());
  }
  return absl::OkStatus();
}

}  // namespace ponder
