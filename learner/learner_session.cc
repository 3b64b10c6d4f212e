#include "learner/learner_session.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/log.h"
#include "common/status_macros.h"
#include "learner/learner_messages.h"
#include "learner/run_report.h"
#include "transport/convert.h"
#include "transport/validation.h"

namespace ponder {
namespace {

constexpr char kWho[] = "learner";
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
      options_(options),
      parts_(parts),
      interrupted_(interrupted),
      ledger_(parts.clock),
      budget_(config.budget_kind, config.budget_seconds, parts.clock),
      roster_(config) {
  weights_message_ =
      WeightsMessage(parts_.training->parameters(), weights_version_);
}

absl::Status LearnerSession::Begin() {
  Log(kWho, absl::StrCat("listening on ", parts_.socket->endpoint(),
                         ", waiting for ", config_.actors, " actor(s); ",
                         config_.env.Canonical(), " n_mcts=", config_.n_mcts,
                         " budget ", config_.budget_seconds, " s ",
                         BudgetKindName(config_.budget_kind), ", schedule ",
                         ScheduleName(parts_.training->schedule())));
  return WriteProgress(state_);
}

double LearnerSession::overshoot_s() const {
  return std::max(0.0, final_used_ - config_.budget_seconds);
}

absl::Status LearnerSession::SendTo(const std::string& peer,
                                    const proto::Envelope& envelope) {
  absl::Status status = parts_.socket->SendTo(peer, envelope);
  const ActorEntry* actor = roster_.Find(peer);
  // Actors leave on their own at a wall deadline; only an unexpected loss
  // is worth a line.
  const bool expected = state_ == proto::RUN_STATE_FINISHING ||
                        (actor != nullptr && actor->final_report);
  if (!status.ok() && !expected) {
    // A vanished actor is not fatal: it may come back with a new Hello.
    Log(kWho, absl::StrCat("could not send to ", peer, ": ", status.message()));
  }
  return absl::OkStatus();
}

proto::Envelope LearnerSession::Start() const {
  return StartMessage(config_.budget_kind, budget_.Remaining(),
                      modeled() ? &parts_.rates : nullptr);
}

proto::Envelope LearnerSession::Pong(uint64_t nonce) const {
  proto::Pong pong;
  pong.set_nonce(nonce);
  pong.set_state(state_);
  pong.set_actors_joined(roster_.size());
  pong.set_actors_expected(config_.actors);
  pong.set_time_s(budget_.Used());
  pong.set_budget_s(config_.budget_seconds);
  pong.set_weights_version(weights_version_);
  pong.set_episodes(stats_.episodes());
  return PongMessage(pong);
}

absl::Status LearnerSession::SendWeights(const std::string& peer,
                                         ActorEntry* actor) {
  if (!roster_.TakeWeightsTurn(actor, weights_version_)) {
    return absl::OkStatus();
  }
  return SendTo(peer, weights_message_);
}

absl::Status LearnerSession::OnHello(const std::string& peer,
                                     const proto::Hello& hello) {
  ActorRoster::Admission admission = roster_.Admit(peer, hello);
  if (admission.refusal.has_value()) {
    Log(kWho, absl::StrCat("refused ", hello.actor_name(), ": ",
                           admission.refusal->reason()));
    return SendTo(peer, RefusalMessage(*admission.refusal));
  }
  ActorEntry* actor = admission.actor;
  if (admission.is_new) {
    Log(kWho,
        absl::StrCat("welcomed ", hello.actor_name(), " as ", actor->name));
  }
  PONDER_RETURN_IF_ERROR(SendTo(
      peer,
      WelcomeMessage(actor->index, parts_.training->schedule(), parts_.shape)));
  // A repeated Hello means the first answer may be lost: resend everything.
  roster_.ResendWeights(actor);
  PONDER_RETURN_IF_ERROR(SendWeights(peer, actor));
  if (running()) PONDER_RETURN_IF_ERROR(SendTo(peer, Start()));
  if (state_ == proto::RUN_STATE_FINISHING) {
    PONDER_RETURN_IF_ERROR(SendTo(peer, StopMessage("the run is ending")));
  }
  return absl::OkStatus();
}

absl::Status LearnerSession::RefuseOtherProtocol(const RawMessage& raw) {
  std::optional<proto::Envelope> refusal = OtherProtocolRefusal(raw);
  if (!refusal.has_value()) return absl::OkStatus();
  Log(kWho, absl::StrCat("refused a peer: ", refusal->refusal().reason()));
  return SendTo(raw.peer, *refusal);
}

absl::Status LearnerSession::Publish() {
  ++weights_version_;
  {
    LedgerScope scope(&ledger_, TimeCategory::kMessaging);
    weights_message_ =
        WeightsMessage(parts_.training->parameters(), weights_version_);
    for (const auto& [peer, actor] : roster_.by_peer()) {
      PONDER_RETURN_IF_ERROR(SendWeights(peer, roster_.Find(peer)));
    }
  }
  const LossMeans losses = parts_.training->TakeLossesSincePublish();
  LearnerRow row;
  row.time_s = budget_.Used();
  row.updates = parts_.training->updates();
  row.loss = losses.Mean(losses.loss);
  row.value_loss = losses.Mean(losses.value_loss);
  row.policy_loss = losses.Mean(losses.policy_loss);
  row.buffer_size = static_cast<int64_t>(parts_.training->buffer().size());
  row.weights_version = weights_version_;
  row.samples_received = stats_.samples_received();
  row.samples_dropped = stats_.samples_dropped();
  return parts_.writer->AppendLearner(row);
}

void LearnerSession::ChargeTraining() {
  if (modeled()) {
    budget_.SetOwnModeled(parts_.rates.Seconds(parts_.training->counts()));
  }
}

absl::Status LearnerSession::TrainOnEpisode() {
  {
    LedgerScope scope(&ledger_, TimeCategory::kLearn);
    PONDER_RETURN_IF_ERROR(parts_.training->TrainOnEpisode());
  }
  ChargeTraining();
  return Publish();
}

absl::Status LearnerSession::TrainAsync() {
  LedgerScope scope(&ledger_, TimeCategory::kLearn);
  for (int i = 0; i < options_.updates_per_poll && running() &&
                  parts_.training->AsyncWorkDue();
       ++i) {
    PONDER_RETURN_IF_ERROR(parts_.training->Step(/*first_of_call=*/i == 0));
    ChargeTraining();
    if (parts_.training->PublishDue()) PONDER_RETURN_IF_ERROR(Publish());
  }
  return absl::OkStatus();
}

absl::Status LearnerSession::OnSamples(const std::string& peer,
                                       ActorEntry* actor,
                                       const proto::SampleBatch& part) {
  // A duplicate (never expected from a DEALER) is acknowledged again only.
  if (part.sequence() > actor->last_sequence) {
    actor->last_sequence = part.sequence();
    actor->counts = FromProto(part.counts());
    if (modeled()) {
      budget_.ReportPeer(actor->index, parts_.rates.Seconds(actor->counts));
    }
    absl::StatusOr<const proto::SampleBatch*> episode =
        assembler_.Add(actor->index, part);
    if (!episode.ok()) {
      stats_.AddBadMessage();
      bad_message_log_.Record(
          kWho, absl::StrCat("dropped a bad message (", stats_.bad_messages(),
                             " so far): ", episode.status().message()));
    } else if (*episode != nullptr) {
      PONDER_RETURN_IF_ERROR(OnEpisode(actor, **episode));
    }
  }
  return SendTo(peer, SampleAckMessage(part.sequence(), weights_version_,
                                       budget_.Remaining()));
}

absl::Status LearnerSession::OnEpisode(ActorEntry* actor,
                                       const proto::SampleBatch& batch) {
  const int64_t dropped = parts_.training->AddEpisode(batch, weights_version_);
  stats_.AddBatch(batch, dropped);
  const proto::EpisodeResult& result = batch.result();
  if (result.finished() && state_ != proto::RUN_STATE_WAITING_FOR_ACTORS) {
    EpisodeRow row;
    row.time_s = budget_.Used();
    row.actor = actor->name;
    row.episode = batch.episode();
    row.weights_version = batch.weights_version();
    row.result = result;
    row.replay_terminated_share = parts_.training->replay_terminated_share();
    stats_.AddEpisode(row.time_s, result.total_return());
    PONDER_RETURN_IF_ERROR(parts_.writer->AppendEpisode(row));
  } else {
    stats_.AddUnfinishedEpisode();
  }
  if (parts_.training->sync() && result.finished() && running() &&
      !budget_.Exhausted()) {
    return TrainOnEpisode();
  }
  return absl::OkStatus();
}

void LearnerSession::OnLedgerReport(ActorEntry* actor,
                                    const proto::LedgerReport& report) {
  actor->ledger.wall = FromProto(report.wall());
  actor->ledger.cpu = FromProto(report.cpu());
  actor->bad_messages = report.bad_messages();
  if (config_.budget_kind == BudgetKind::kCpu) {
    budget_.ReportPeer(actor->index, actor->ledger.cpu.Total());
  }
  // A modeled budget charges an actor at its batches and its final report
  // only: those are deterministic points, so a sync run stops at the same
  // place however its periodic reports are timed.
  actor->counts = FromProto(report.counts());
  if (report.final() && modeled()) {
    budget_.ReportPeer(actor->index, parts_.rates.Seconds(actor->counts));
  }
  if (report.final() && !actor->final_report) {
    actor->final_report = true;
    Log(kWho, absl::StrCat(actor->name, " has stopped"));
  }
}

absl::Status LearnerSession::Handle(const RawMessage& raw) {
  absl::StatusOr<proto::Envelope> envelope =
      raw.well_formed
          ? DecodeEnvelope(raw.payload, parts_.shape, Receiver::kLearner)
          : absl::InvalidArgumentError("message of several frames");
  ActorEntry* actor = roster_.Find(raw.peer);
  if (envelope.ok() && actor == nullptr && !envelope->has_hello() &&
      !envelope->has_ping()) {
    envelope = absl::InvalidArgumentError(
        "a message from a peer that has not said Hello");
  } else if (envelope.ok() && envelope->has_sample_batch() &&
             envelope->sample_batch().actor_index() != actor->index) {
    envelope = absl::InvalidArgumentError(absl::StrCat(
        "samples claiming to come from actor ",
        envelope->sample_batch().actor_index(), " sent by ", actor->name));
  }
  if (!envelope.ok()) {
    stats_.AddBadMessage();
    bad_message_log_.Record(
        kWho, absl::StrCat("dropped a bad message (", stats_.bad_messages(),
                           " so far): ", envelope.status().message()));
    return RefuseOtherProtocol(raw);
  }
  switch (envelope->body_case()) {
    case proto::Envelope::kHello:
      return OnHello(raw.peer, envelope->hello());
    case proto::Envelope::kSampleBatch:
      return OnSamples(raw.peer, actor, envelope->sample_batch());
    case proto::Envelope::kWeightsAck:
      roster_.AcknowledgeWeights(actor, envelope->weights_ack().version());
      return SendWeights(raw.peer, actor);
    case proto::Envelope::kLedgerReport:
      OnLedgerReport(actor, envelope->ledger_report());
      return absl::OkStatus();
    case proto::Envelope::kPing:
      return SendTo(raw.peer, Pong(envelope->ping().nonce()));
    default:
      return absl::OkStatus();  // validation admits nothing else
  }
}

void LearnerSession::BeginFinishing(const std::string& reason) {
  if (state_ == proto::RUN_STATE_FINISHING) return;
  Log(kWho, absl::StrCat("stopping: ", reason));
  state_ = proto::RUN_STATE_FINISHING;
  finishing_since_ = parts_.clock->WallSeconds();
  const proto::Envelope stop = StopMessage(reason);
  for (const auto& [peer, actor] : roster_.by_peer()) {
    if (!actor.final_report) SendTo(peer, stop).IgnoreError();
  }
}

absl::Status LearnerSession::MaybeStartBudget() {
  if (state_ != proto::RUN_STATE_WAITING_FOR_ACTORS ||
      roster_.ready() < config_.actors) {
    return absl::OkStatus();
  }
  budget_.Start();
  ledger_.Restart();
  state_ = proto::RUN_STATE_RUNNING;
  next_checkpoint_ = config_.ResolvedCheckpointEvery();
  Log(kWho, "all actors hold weights: the budget starts");
  const proto::Envelope start = Start();
  for (const auto& [peer, actor] : roster_.by_peer()) {
    PONDER_RETURN_IF_ERROR(SendTo(peer, start));
  }
  return absl::OkStatus();
}

absl::Status LearnerSession::MaybeCheckpoint() {
  if (!running() || budget_.Used() < next_checkpoint_) {
    return absl::OkStatus();
  }
  const int64_t seconds = std::llround(next_checkpoint_);
  next_checkpoint_ += config_.ResolvedCheckpointEvery();
  if (seconds <= 0) return absl::OkStatus();
  LedgerScope scope(&ledger_, TimeCategory::kOther);
  const CheckpointFile checkpoint =
      parts_.writer->directory().IntermediateCheckpoint(seconds);
  PONDER_RETURN_IF_ERROR(parts_.training->SaveCheckpoint(checkpoint.path));
  const ReplayBuffer& buffer = parts_.training->buffer();
  std::vector<const Sample*> states;
  states.reserve(buffer.size());
  for (size_t i = 0; i < buffer.size(); ++i) states.push_back(&buffer.at(i));
  return parts_.writer->WriteStates(checkpoint.states_path, states);
}

absl::Status LearnerSession::WriteProgress(proto::RunState state) {
  const double used = std::max(budget_.Used(), 1e-9);
  RunProgress progress;
  progress.time_s = budget_.Used();
  progress.budget_s = config_.budget_seconds;
  progress.budget_kind = config_.budget_kind;
  progress.episodes = stats_.episodes();
  progress.recent_mean_return = stats_.RecentMeanReturn();
  if (budget_.started()) {
    progress.traces_per_s = stats_.traces() / used;
    progress.updates_per_s = parts_.training->updates() / used;
  }
  progress.weights_version = weights_version_;
  progress.actors_joined = roster_.size();
  progress.actors_expected = config_.actors;
  progress.state = state;
  return parts_.writer->WriteProgress(progress);
}

absl::Status LearnerSession::Step() {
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
    if (!message->has_value()) break;
    {
      LedgerScope scope(&ledger_, TimeCategory::kMessaging);
      PONDER_RETURN_IF_ERROR(Handle(**message));
    }
    wait = 0.0;
  }
  if (interrupted_() && state_ != proto::RUN_STATE_FINISHING) {
    interrupted_run_ = true;
    BeginFinishing("interrupted by a signal");
  }
  PONDER_RETURN_IF_ERROR(MaybeStartBudget());
  if (running()) {
    PONDER_RETURN_IF_ERROR(TrainAsync());
    PONDER_RETURN_IF_ERROR(MaybeCheckpoint());
    if (budget_.Exhausted()) BeginFinishing("the budget is spent");
  }
  const double now = parts_.clock->WallSeconds();
  if (now >= next_progress_) {
    next_progress_ = now + options_.progress_every_s;
    LedgerScope scope(&ledger_, TimeCategory::kOther);
    PONDER_RETURN_IF_ERROR(WriteProgress(state_));
  }
  if (state_ == proto::RUN_STATE_FINISHING) {
    const bool all_final = roster_.AllFinal();
    if (all_final || now - finishing_since_ > options_.stop_grace_s) {
      if (!all_final) Log(kWho, "some actors did not report before the grace");
      final_used_ = budget_.Used();
      state_ = proto::RUN_STATE_DONE;
    }
  }
  return absl::OkStatus();
}

absl::Status LearnerSession::Finish() {
  PONDER_RETURN_IF_ERROR(parts_.training->SaveCheckpoint(
      parts_.writer->directory().final_checkpoint()));
  RunReportInputs inputs{.config = config_,
                         .parts = parts_,
                         .ledger = ledger_.Totals(),
                         .roster = roster_,
                         .stats = stats_,
                         .weights_version = weights_version_,
                         .elapsed_s = final_used_};
  PONDER_RETURN_IF_ERROR(parts_.writer->WriteBudget(MakeBudgetReport(inputs)));
  RunSummary summary = MakeRunSummary(inputs);
  summary.finished = !interrupted_run_ && budget_.started();
  PONDER_RETURN_IF_ERROR(parts_.writer->WriteSummary(summary));
  return WriteProgress(proto::RUN_STATE_DONE);
}

void LearnerSession::Fail() {
  WriteProgress(proto::RUN_STATE_FAILED).IgnoreError();
}

}  // namespace ponder
