#include "learner/learner_session.h"

#include <optional>
#include <string>

#include "absl/strings/str_cat.h"
#include "common/log.h"
#include "common/random_id.h"
#include "common/status_macros.h"
#include "transport/validation.h"

namespace ponder {
namespace {

// Messages handled per turn before the budget is looked at again.
constexpr int kMessagesPerStep = 64;
// How long an idle turn waits for a message.
constexpr double kIdleWait_s = 0.005;

}  // namespace

LearnerSession::LearnerSession(const ExperimentConfig& config,
                               const LearnerOptions& options,
                               const LearnerParts& parts,
                               absl::FunctionRef<bool()> interrupted)
    : config_(config),
      parts_(parts),
      interrupted_(interrupted),
      run_id_(RandomId()),
      ledger_(parts.clock),
      budget_(BudgetMeter::Make(config.budget_kind, config.budget_seconds,
                                parts.clock, parts.prices)),
      roster_(config),
      outbox_(parts.socket, roster_, state_, parts.clock),
      training_(config, options, parts_, state_, &ledger_, budget_.get(),
                &roster_, stats_, &outbox_),
      checkpoints_(config, parts_, state_, &ledger_, budget_.get(), roster_,
                   stats_, &training_),
      admission_(config, parts_, state_, run_id_, *budget_, &roster_, stats_,
                 &training_, &outbox_),
      intake_(config, parts_, state_, run_id_, budget_.get(), &stats_,
              &training_, &outbox_),
      finishing_(config, options, parts_, state_, &ledger_, *budget_, &roster_,
                 stats_, training_, &checkpoints_, &outbox_) {
  parts_.socket->StampRunId(run_id_);
}

absl::Status LearnerSession::Restore(const proto::SessionState& state) {
  training_.Restore(state.weights_version());
  stats_ = RunStatistics::FromState(state.statistics());
  PONDER_RETURN_IF_ERROR(roster_.Restore(state.slots(), state.departures()));
  checkpoints_.Restore(state);
  return absl::OkStatus();
}

absl::Status LearnerSession::Begin() {
  Log(kLearnerLog,
      absl::StrCat("listening on ", parts_.socket->endpoint(), ", waiting for ",
                   config_.actors, " actor(s); ", config_.env.Canonical(),
                   " n_mcts=", config_.n_mcts, " budget ",
                   config_.budget_seconds, " s ",
                   BudgetKindName(config_.budget_kind), ", schedule ",
                   ScheduleName(parts_.training->schedule())));
  return finishing_.WriteProgress(state_);
}

absl::Status LearnerSession::Handle(const RawMessage& raw) {
  absl::StatusOr<proto::Envelope> envelope =
      raw.well_formed
          ? DecodeEnvelope(raw.payload, parts_.shape, Receiver::kLearner)
          : absl::InvalidArgumentError("message of several frames");
  ActorEntry* actor = roster_.Find(raw.peer);
  if (envelope.ok() && actor == nullptr && envelope->run_id() == run_id_ &&
      !envelope->has_hello()) {
    return admission_.RefuseReplaced(raw.peer);
  }
  if (envelope.ok()) {
    absl::Status in_context = intake_.CheckInContext(*envelope, actor);
    if (!in_context.ok()) envelope = in_context;
  }
  if (envelope.ok() && actor != nullptr) {
    roster_.Heard(actor, parts_.clock->WallSeconds());
  }
  if (!envelope.ok()) {
    intake_.DropBadMessage(envelope.status());
    return admission_.RefuseOtherProtocol(raw);
  }
  switch (envelope->body_case()) {
    case proto::Envelope::kHello:
      return admission_.OnHello(raw.peer, envelope->hello());
    case proto::Envelope::kSampleBatch:
      return intake_.OnSamples(raw.peer, actor, envelope->sample_batch());
    case proto::Envelope::kWeightsAck:
      return training_.OnWeightsAck(raw.peer, actor,
                                    envelope->weights_ack().version());
    case proto::Envelope::kLedgerReport:
      intake_.OnLedgerReport(actor, envelope->ledger_report());
      finishing_.OnLedgerReport(actor, envelope->ledger_report());
      return absl::OkStatus();
    case proto::Envelope::kPing:
      return admission_.OnPing(raw.peer, envelope->ping().nonce(),
                               /*admitted=*/actor != nullptr);
    default:
      return absl::OkStatus();  // validation admits nothing else
  }
}

void LearnerSession::BeginFinishing(const std::string& reason) {
  if (state_ == proto::RUN_STATE_FINISHING) return;
  state_ = proto::RUN_STATE_FINISHING;
  finishing_.Begin(reason);
}

absl::Status LearnerSession::MaybeStartBudget() {
  if (state_ != proto::RUN_STATE_WAITING_FOR_ACTORS ||
      !admission_.QuorumReached()) {
    return absl::OkStatus();
  }
  checkpoints_.StartBudget();
  ledger_.Restart();
  state_ = proto::RUN_STATE_RUNNING;
  checkpoints_.OnBudgetStarted();
  return admission_.AnnounceStart(checkpoints_.resumed());
}

absl::StatusOr<bool> LearnerSession::HandleInbox() {
  double wait =
      parts_.training->AsyncWorkDue() && running() ? 0.0 : kIdleWait_s;
  for (int handled = 0; handled < kMessagesPerStep; ++handled) {
    absl::StatusOr<std::optional<RawMessage>> message;
    {
      LedgerScope scope(&ledger_, wait > 0.0 ? TimeCategory::kWaiting
                                             : TimeCategory::kMessaging);
      message = parts_.socket->Receive(wait);
    }
    PONDER_RETURN_IF_ERROR(message.status());
    if (!message->has_value()) return true;
    {
      LedgerScope scope(&ledger_, TimeCategory::kMessaging);
      PONDER_RETURN_IF_ERROR(Handle(**message));
    }
    wait = 0.0;
  }
  return false;
}

absl::Status LearnerSession::Step() {
  PONDER_ASSIGN_OR_RETURN(const bool drained, HandleInbox());
  // Silence means something only once every queued message was heard: a
  // long training pass leaves the actors' messages waiting, not missing.
  if (drained) finishing_.DepartLostActors();
  if (interrupted_() && state_ != proto::RUN_STATE_FINISHING) {
    finishing_.MarkStopped();
    BeginFinishing("interrupted by a signal");
  }
  PONDER_RETURN_IF_ERROR(MaybeStartBudget());
  if (running()) {
    PONDER_RETURN_IF_ERROR(training_.TrainAsync());
    PONDER_RETURN_IF_ERROR(checkpoints_.MaybeCheckpoint());
    if (std::optional<std::string> reason = checkpoints_.StopReason()) {
      finishing_.MarkStopped();
      BeginFinishing(*reason);
    } else if (budget_->Exhausted()) {
      BeginFinishing("the budget is spent");
    }
  }
  const double now = parts_.clock->WallSeconds();
  finishing_.WriteProgressIfDue(now);
  if (state_ == proto::RUN_STATE_FINISHING && finishing_.Over(now)) {
    state_ = proto::RUN_STATE_DONE;
  }
  return absl::OkStatus();
}

absl::Status LearnerSession::Finish() { return finishing_.Finish(); }

void LearnerSession::Fail() {
  finishing_.WriteProgress(proto::RUN_STATE_FAILED).IgnoreError();
}

}  // namespace ponder
