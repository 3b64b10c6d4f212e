#include "learner/learner_session.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <thread>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/log.h"
#include "common/status_macros.h"
#include "learner/claim_checks.h"
#include "learner/learner_messages.h"
#include "learner/resume_point.h"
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
// What a ledger report may claim beyond the wall time that has passed: the
// actor's clock and ours differ a little, and its report travels.
constexpr double kLedgerSlack_s = 2.0;

uint64_t NewRunId() {
  std::random_device entropy;
  uint64_t id = 0;
  while (id == 0) id = static_cast<uint64_t>(entropy()) << 32 | entropy();
  return id;
}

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
      budget_(BudgetMeter::Make(config.budget_kind, config.budget_seconds,
                                parts.clock, parts.prices)),
      roster_(config),
      run_id_(NewRunId()),
      began_s_(parts.clock->WallSeconds()) {
  parts_.socket->StampRunId(run_id_);
  weights_message_ =
      WeightsMessage(parts_.training->parameters(), weights_version_);
}

absl::Status LearnerSession::Restore(const proto::SessionState& state) {
  weights_version_ = state.weights_version();
  weights_message_ =
      WeightsMessage(parts_.training->parameters(), weights_version_);
  stats_ = RunStatistics::FromState(state.statistics());
  PONDER_RETURN_IF_ERROR(roster_.Restore(state.slots(), state.departures()));
  learner_carried_.wall = FromProto(state.learner_wall());
  learner_carried_.cpu = FromProto(state.learner_cpu());
  next_checkpoint_ = state.next_checkpoint_s();
  checkpoint_failures_ = state.checkpoint_failures();
  refused_before_resume_ = state.refused_connections();
  resume_points_ = state.number();
  resumed_ = state;
  Log(kWho,
      absl::StrCat("resuming at ", state.budget_used_s(),
                   " s into the budget: weights version ", weights_version_,
                   ", ", stats_.episodes(), " episodes so far"));
  return absl::OkStatus();
}

int64_t LearnerSession::RefusedConnections() {
  return refused_before_resume_ + parts_.socket->refused_connections();
}

LedgerTotals LearnerSession::LearnerLedger() const {
  LedgerTotals total = learner_carried_;
  const LedgerTotals own = ledger_.Totals();
  total.wall += own.wall;
  total.cpu += own.cpu;
  return total;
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
                        actor == nullptr || actor->final_report ||
                        actor->departed;
  if (!status.ok() && !expected) {
    // A vanished actor is not fatal: it may come back with a new Hello.
    Log(kWho, absl::StrCat("could not send to ", peer, ": ", status.message()));
  }
  return absl::OkStatus();
}

proto::Envelope LearnerSession::Start() const { return StartMessage(*budget_); }

proto::Envelope LearnerSession::Pong(uint64_t nonce, bool reveal_state) const {
  proto::Pong pong;
  pong.set_nonce(nonce);
  // A stranger learns that the learner is alive, nothing more.
  if (!reveal_state) return PongMessage(pong);
  pong.set_state(state_);
  pong.set_actors_joined(roster_.size());
  pong.set_actors_expected(config_.actors);
  pong.set_time_s(budget_->Used());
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
  ActorRoster::Admission admission =
      roster_.Admit(peer, hello, parts_.clock->WallSeconds());
  if (admission.refusal.has_value()) {
    // Rate limited: a stranger may say Hello a million times.
    refusal_log_.Record(kWho, absl::StrCat("refused ", hello.actor_name(), ": ",
                                           admission.refusal->reason()));
    return SendTo(peer, RefusalMessage(*admission.refusal));
  }
  ActorEntry* actor = admission.actor;
  const proto::Envelope welcome = WelcomeMessage(
      *actor, parts_.training->schedule(), parts_.shape, run_id_);
  // A repeated Hello gets the Welcome again and nothing else: the weights
  // go only after the previous ones were acknowledged.
  if (!admission.is_new) return SendTo(peer, welcome);
  Log(kWho,
      absl::StrCat(
          admission.replacement ? "a replacement took " : "welcomed ",
          hello.actor_name(), " as ", actor->name,
          admission.replacement
              ? absl::StrCat(" (process ", actor->processes, " of the slot)")
              : ""));
  PONDER_RETURN_IF_ERROR(SendTo(peer, welcome));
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
    for (const ActorEntry& slot : roster_.slots()) {
      PONDER_RETURN_IF_ERROR(SendWeights(slot.peer, roster_.Find(slot.peer)));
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
  return parts_.writer->AppendLearner(row);
}

void LearnerSession::ChargeTraining() {
  budget_->ChargeLearner(parts_.training->counts());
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
    absl::StatusOr<const proto::SampleBatch*> episode =
        assembler_.Add(actor->index, part);
    if (episode.ok() && *episode != nullptr) {
      // The whole episode's claims, against the slot's previous episode.
      absl::Status claims = CheckBatchClaims(*actor, **episode, config_,
                                             parts_.shape.max_episode_steps);
      if (!claims.ok()) episode = claims;
    }
    if (!episode.ok()) {
      stats_.AddBadMessage();
      bad_message_log_.Record(
          kWho, absl::StrCat("dropped a bad message (", stats_.bad_messages(),
                             " so far): ", episode.status().message()));
    } else if (*episode != nullptr) {
      const proto::SampleBatch& whole = **episode;
      // Counts are taken only from an episode whose claims hold.
      actor->counts = FromProto(whole.counts());
      actor->batch_counts = actor->counts;
      // Where the slot's play continues, in the learner's own terms.
      actor->resume_point = whole.resume_point();
      actor->resume_point.set_next_episode(whole.episode() + 1);
      *actor->resume_point.mutable_counts() = whole.counts();
      budget_->ChargePeerCounts(actor->index, actor->TotalCounts());
      PONDER_RETURN_IF_ERROR(OnEpisode(actor, whole));
    }
  }
  return SendTo(peer, SampleAckMessage(part.sequence(), weights_version_,
                                       budget_->Remaining()));
}

absl::Status LearnerSession::OnEpisode(ActorEntry* actor,
                                       const proto::SampleBatch& batch) {
  const int64_t dropped = parts_.training->AddEpisode(batch, weights_version_);
  stats_.AddBatch(batch, dropped);
  const proto::EpisodeResult& result = batch.result();
  if (result.finished() && state_ != proto::RUN_STATE_WAITING_FOR_ACTORS) {
    EpisodeRow row;
    row.time_s = budget_->Used();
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
      !budget_->Exhausted()) {
    return TrainOnEpisode();
  }
  return absl::OkStatus();
}

void LearnerSession::OnLedgerReport(ActorEntry* actor,
                                    const proto::LedgerReport& report) {
  actor->ledger.wall = FromProto(report.wall());
  actor->ledger.cpu = FromProto(report.cpu());
  actor->bad_messages = report.bad_messages();
  budget_->ChargePeerLedger(actor->index, actor->TotalLedger());
  // An actor's counts are exact at its batches and its final report, not
  // at a periodic report: so a sync run stops at the same place however its
  // reports are timed.
  actor->counts = FromProto(report.counts());
  if (report.final()) {
    budget_->ChargePeerCounts(actor->index, actor->TotalCounts());
  }
  if (report.final() && !actor->final_report) {
    used_at_last_final_ = budget_->Used();
    const bool run_goes_on =
        report.departing() && state_ != proto::RUN_STATE_FINISHING;
    roster_.FinalReport(actor, run_goes_on);
    Log(kWho, absl::StrCat(actor->name, " has stopped",
                           run_goes_on ? " before the run's end: its slot "
                                         "awaits a replacement"
                                       : ""));
  }
}

absl::Status LearnerSession::CheckInContext(const proto::Envelope& envelope,
                                            const ActorEntry* actor) const {
  const bool opening = envelope.has_hello() || envelope.has_ping();
  if (envelope.run_id() != run_id_ && !(opening && envelope.run_id() == 0)) {
    return absl::InvalidArgumentError(
        "a message of another run (an earlier learner's actor?)");
  }
  if (actor == nullptr) {
    if (opening) return absl::OkStatus();
    return absl::InvalidArgumentError(
        "a message from a peer that has not been admitted");
  }
  if (envelope.has_sample_batch()) {
    const proto::SampleBatch& batch = envelope.sample_batch();
    if (batch.actor_index() != actor->index) {
      return absl::InvalidArgumentError(
          absl::StrCat("samples claiming to come from actor ",
                       batch.actor_index(), " sent by ", actor->name));
    }
    // The episode's claims are checked once all its parts are in.
    return CheckCountsGrow(actor->counts, FromProto(batch.counts()),
                           "sample_batch");
  }
  if (envelope.has_ledger_report()) {
    const double passed = parts_.clock->WallSeconds() - began_s_;
    const proto::LedgerReport& report = envelope.ledger_report();
    const double wall = FromProto(report.wall()).Total();
    const double cpu = FromProto(report.cpu()).Total();
    const double cores = std::max(1u, std::thread::hardware_concurrency());
    if (wall > passed + kLedgerSlack_s ||
        cpu > cores * (passed + kLedgerSlack_s)) {
      return absl::InvalidArgumentError(absl::StrCat(
          "a ledger claiming ", wall, " s wall and ", cpu, " s CPU when ",
          passed, " s have passed since the learner began"));
    }
    return CheckReportClaims(*actor, FromProto(report.counts()), config_,
                             parts_.shape.max_episode_steps);
  }
  return absl::OkStatus();
}

absl::Status LearnerSession::Handle(const RawMessage& raw) {
  absl::StatusOr<proto::Envelope> envelope =
      raw.well_formed
          ? DecodeEnvelope(raw.payload, parts_.shape, Receiver::kLearner)
          : absl::InvalidArgumentError("message of several frames");
  ActorEntry* actor = roster_.Find(raw.peer);
  if (envelope.ok() && actor == nullptr && envelope->run_id() == run_id_ &&
      !envelope->has_hello()) {
    // Welcomed once, its slot since given to a replacement (it fell silent
    // and was presumed dead): it must stop rather than wait for answers.
    refusal_log_.Record(kWho, "refused a replaced actor that spoke again");
    proto::Refusal refusal;
    refusal.set_reason(
        "this actor fell silent and its slot was given to a replacement");
    return SendTo(raw.peer, RefusalMessage(refusal));
  }
  if (envelope.ok()) {
    absl::Status in_context = CheckInContext(*envelope, actor);
    if (!in_context.ok()) envelope = in_context;
  }
  if (envelope.ok() && actor != nullptr) {
    roster_.Heard(actor, parts_.clock->WallSeconds());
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
      return SendTo(raw.peer,
                    Pong(envelope->ping().nonce(),
                         actor != nullptr || parts_.peers_authenticated));
    default:
      return absl::OkStatus();  // validation admits nothing else
  }
}

void LearnerSession::BeginFinishing(const std::string& reason) {
  if (state_ == proto::RUN_STATE_FINISHING) return;
  Log(kWho, absl::StrCat("stopping: ", reason));
  state_ = proto::RUN_STATE_FINISHING;
  finishing_since_ = parts_.clock->WallSeconds();
  used_at_finishing_ = budget_->Used();
  const proto::Envelope stop = StopMessage(reason);
  for (const ActorEntry& slot : roster_.slots()) {
    if (!slot.final_report && !slot.departed) {
      SendTo(slot.peer, stop).IgnoreError();
    }
  }
}

void LearnerSession::DepartLostActors() {
  // Once the run is finishing, actors leave because they were told to stop,
  // and the dropped connection can be noticed before the final report sent
  // just ahead of it: not a departure yet. One that never reports departs
  // at the end of the stop grace (DepartDroppedUnreported).
  const bool finishing = state_ == proto::RUN_STATE_FINISHING;
  for (std::string& peer : parts_.socket->TakeDisconnectedPeers()) {
    if (finishing) {
      dropped_while_finishing_.push_back(std::move(peer));
      continue;
    }
    ActorEntry* actor = roster_.Find(peer);
    if (actor != nullptr && roster_.Depart(actor)) {
      Log(kWho, absl::StrCat(actor->name,
                             "'s connection dropped: it departed; "
                             "its slot awaits a replacement"));
    }
  }
  for (const ActorEntry* actor : roster_.DepartSilent(
           parts_.clock->WallSeconds(), options_.actor_timeout_s)) {
    Log(kWho, absl::StrCat(actor->name, " has been silent for ",
                           options_.actor_timeout_s,
                           " s: it departed; its slot awaits a replacement"));
  }
}

void LearnerSession::DepartDroppedUnreported() {
  for (const std::string& peer : dropped_while_finishing_) {
    ActorEntry* actor = roster_.Find(peer);
    if (actor != nullptr && roster_.Depart(actor)) {
      Log(kWho, absl::StrCat(actor->name,
                             "'s connection dropped while the run finished "
                             "and it never sent its final report: it "
                             "departed"));
    }
  }
}

absl::Status LearnerSession::MaybeStartBudget() {
  if (state_ != proto::RUN_STATE_WAITING_FOR_ACTORS ||
      roster_.ready() < config_.actors) {
    return absl::OkStatus();
  }
  budget_->Start(resumed_.has_value() ? resumed_->budget_used_s() : 0.0,
                 learner_carried_);
  ledger_.Restart();
  state_ = proto::RUN_STATE_RUNNING;
  if (resumed_.has_value()) {
    // The slots' earlier processes stay charged.
    for (const ActorEntry& slot : roster_.slots()) {
      budget_->ChargePeerLedger(slot.index, slot.TotalLedger());
      budget_->ChargePeerCounts(slot.index, slot.TotalCounts());
    }
    ChargeTraining();
  } else {
    next_checkpoint_ = config_.ResolvedCheckpointEvery();
  }
  Log(kWho, absl::StrCat("all actors hold weights: the budget ",
                         resumed_.has_value() ? "goes on" : "starts"));
  const proto::Envelope start = Start();
  for (const ActorEntry& slot : roster_.slots()) {
    if (!slot.departed) PONDER_RETURN_IF_ERROR(SendTo(slot.peer, start));
  }
  return absl::OkStatus();
}

absl::Status LearnerSession::MaybeCheckpoint() {
  if (!running() || budget_->Used() < next_checkpoint_) {
    return absl::OkStatus();
  }
  const int64_t seconds = std::llround(next_checkpoint_);
  const double every = config_.ResolvedCheckpointEvery();
  next_checkpoint_ += every;
  if (seconds <= 0) return absl::OkStatus();
  LedgerScope scope(&ledger_, TimeCategory::kOther);
  absl::Status status = WriteCheckpoint(seconds);
  if (!status.ok()) {
    // A full disk or a flaky volume must not end a run that can still
    // finish: the final checkpoint and reports may yet be written.
    ++checkpoint_failures_;
    next_checkpoint_ = budget_->Used() + every / 10.0;
    Log(kWho, absl::StrCat(
                  "the checkpoint at ", seconds, " s failed (trying again at ",
                  std::llround(next_checkpoint_), " s): ", status.message()));
  }
  return absl::OkStatus();
}

absl::Status LearnerSession::WriteCheckpoint(int64_t seconds) {
  const CheckpointFile checkpoint =
      parts_.writer->directory().IntermediateCheckpoint(seconds);
  PONDER_RETURN_IF_ERROR(parts_.training->SaveCheckpoint(checkpoint.path));
  const ReplayBuffer& buffer = parts_.training->buffer();
  std::vector<const Sample*> states;
  states.reserve(buffer.size());
  for (size_t i = 0; i < buffer.size(); ++i) states.push_back(&buffer.at(i));
  PONDER_RETURN_IF_ERROR(
      parts_.writer->WriteStates(checkpoint.states_path, states));
  return WriteResumePoint();
}

absl::Status LearnerSession::WriteResumePoint() {
  const RunDirectory& directory = parts_.writer->directory();
  const int64_t number = resume_points_ + 1;
  PONDER_RETURN_IF_ERROR(
      parts_.training->SaveState(directory.ResumeTraining(number)));
  proto::SessionState state;
  state.set_number(number);
  state.set_weights_version(weights_version_);
  state.set_budget_used_s(budget_->Used());
  const LedgerTotals learner = LearnerLedger();
  ToProto(learner.wall, state.mutable_learner_wall());
  ToProto(learner.cpu, state.mutable_learner_cpu());
  roster_.SaveTo(state.mutable_slots());
  *state.mutable_statistics() = stats_.State();
  state.set_episode_rows(parts_.writer->episode_rows());
  state.set_learner_rows(parts_.writer->learner_rows());
  state.set_next_checkpoint_s(next_checkpoint_);
  state.set_departures(roster_.departures());
  state.set_checkpoint_failures(checkpoint_failures_);
  state.set_refused_connections(RefusedConnections());
  PONDER_RETURN_IF_ERROR(
      ponder::WriteResumePoint(directory.resume_state(), state));
  // The point written names its own training state; the previous one's
  // is no longer needed.
  std::error_code ignored;
  std::filesystem::remove(directory.ResumeTraining(resume_points_), ignored);
  resume_points_ = number;
  return absl::OkStatus();
}

absl::Status LearnerSession::WriteProgress(proto::RunState state) {
  const double used = std::max(budget_->Used(), 1e-9);
  RunProgress progress;
  progress.time_s = budget_->Used();
  progress.budget_s = config_.budget_seconds;
  progress.budget_kind = config_.budget_kind;
  progress.episodes = stats_.episodes();
  progress.recent_mean_return = stats_.RecentMeanReturn();
  if (budget_->started()) {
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
  bool drained = false;
  for (int handled = 0; handled < kMessagesPerStep; ++handled) {
    absl::StatusOr<std::optional<RawMessage>> message;
    {
      LedgerScope scope(&ledger_, wait > 0.0 ? TimeCategory::kWaiting
                                             : TimeCategory::kMessaging);
      message = parts_.socket->Receive(wait);
    }
    PONDER_RETURN_IF_ERROR(message.status());
    if (!message->has_value()) {
      drained = true;
      break;
    }
    {
      LedgerScope scope(&ledger_, TimeCategory::kMessaging);
      PONDER_RETURN_IF_ERROR(Handle(**message));
    }
    wait = 0.0;
  }
  // Silence means something only once every queued message was heard: a
  // long training pass leaves the actors' messages waiting, not missing.
  if (drained) DepartLostActors();
  if (interrupted_() && state_ != proto::RUN_STATE_FINISHING) {
    interrupted_run_ = true;
    BeginFinishing("interrupted by a signal");
  }
  PONDER_RETURN_IF_ERROR(MaybeStartBudget());
  if (running()) {
    PONDER_RETURN_IF_ERROR(TrainAsync());
    PONDER_RETURN_IF_ERROR(MaybeCheckpoint());
    if (budget_->Exhausted()) BeginFinishing("the budget is spent");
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
      if (!all_final) {
        Log(kWho, "some actors did not report before the grace");
        DepartDroppedUnreported();
      }
      final_used_ = std::max(used_at_finishing_, used_at_last_final_);
      state_ = proto::RUN_STATE_DONE;
    }
  }
  return absl::OkStatus();
}

absl::Status LearnerSession::Finish() {
  // The reports are written even when the checkpoint cannot be: they hold
  // the run's result.
  const absl::Status checkpoint = parts_.training->SaveCheckpoint(
      parts_.writer->directory().final_checkpoint());
  if (!checkpoint.ok()) {
    ++checkpoint_failures_;
    Log(kWho,
        absl::StrCat("the final checkpoint failed: ", checkpoint.message()));
  }
  if (interrupted_run_ && budget_->started()) {
    // A stopped run (SIGTERM: a preempted pod, Ctrl-C) resumes from here.
    absl::Status resume = WriteResumePoint();
    if (!resume.ok()) {
      ++checkpoint_failures_;
      Log(kWho, absl::StrCat("the resume point failed: ", resume.message()));
    }
  }
  RunReportInputs inputs{.config = config_,
                         .parts = parts_,
                         .budget = *budget_,
                         .ledger = LearnerLedger(),
                         .roster = roster_,
                         .stats = stats_,
                         .weights_version = weights_version_,
                         .elapsed_s = final_used_,
                         .checkpoint_failures = checkpoint_failures_,
                         .refused_connections = RefusedConnections()};
  PONDER_RETURN_IF_ERROR(parts_.writer->WriteBudget(MakeBudgetReport(inputs)));
  RunSummary summary = MakeRunSummary(inputs);
  summary.finished = !interrupted_run_ && budget_->started();
  PONDER_RETURN_IF_ERROR(parts_.writer->WriteSummary(summary));
  PONDER_RETURN_IF_ERROR(WriteProgress(proto::RUN_STATE_DONE));
  return checkpoint;
}

void LearnerSession::Fail() {
  WriteProgress(proto::RUN_STATE_FAILED).IgnoreError();
}

}  // namespace ponder
