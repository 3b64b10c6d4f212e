#include "learner/learner_process.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/build_info.h"
#include "common/clock.h"
#include "common/file_util.h"
#include "common/global_budget.h"
#include "common/json.h"
#include "common/log.h"
#include "common/operation_counts.h"
#include "common/status_macros.h"
#include "common/time_ledger.h"
#include "costs/cost_profile.h"
#include "learner/replay_buffer.h"
#include "learner/replay_composition.h"
#include "learner/run_recorder.h"
#include "learner/training_pass.h"
#include "net/layout.h"
#include "net/network.h"
#include "net/trainer.h"
#include "transport/convert.h"
#include "transport/socket.h"
#include "transport/validation.h"
#include "transport/wire_shape.h"

namespace ponder {
namespace {

constexpr char kWho[] = "learner";
// Episodes in progress.json's recent_mean_return.
constexpr size_t kRecentEpisodes = 20;
// The paper's final performance: episodes in the last 15% of the budget.
constexpr double kFinalWindow = 0.15;

enum class State { kWaitingForActors, kRunning, kFinishing, kDone };

const char* StateName(State state) {
  switch (state) {
    case State::kWaitingForActors:
      return "waiting_for_actors";
    case State::kRunning:
      return "running";
    case State::kFinishing:
      return "finishing";
    case State::kDone:
      return "done";
  }
  return "failed";
}

struct ActorState {
  int index = 0;
  std::string name;  // actor-<index>
  std::optional<uint64_t> acked_version;
  bool weights_in_flight = false;
  uint64_t last_sequence = 0;
  LedgerTotals ledger;
  OperationCounts counts;  // as of the newest batch or report
  int64_t bad_messages = 0;
  bool final_report = false;
};

// Running means of the trainer's losses.
struct LossMeans {
  int64_t count = 0;
  double loss = 0.0, value_loss = 0.0, policy_loss = 0.0;
  void Add(double l, double v, double p, int64_t n) {
    loss += l * n;
    value_loss += v * n;
    policy_loss += p * n;
    count += n;
  }
  double Mean(double sum) const { return count > 0 ? sum / count : 0.0; }
};

class LearnerSession {
 public:
  LearnerSession(const ExperimentConfig& config, const LearnerOptions& options,
                 absl::FunctionRef<bool()> interrupted)
      : config_(config),
        options_(options),
        interrupted_(interrupted),
        clock_(RealClock::Get()),
        ledger_(clock_),
        budget_(config.budget_kind, config.budget_seconds, clock_),
        schedule_(config.ResolvedSchedule()),
        buffer_(static_cast<size_t>(config.replay_capacity)),
        replay_composition_(config.replay_capacity),
        rng_(config.seed) {}

  absl::Status Run();

 private:
  absl::Status Setup();
  absl::Status Step();
  absl::Status Handle(const RawMessage& raw);
  absl::Status OnHello(const std::string& peer, const proto::Hello& hello);
  absl::Status OnSamples(ActorState* actor, const proto::SampleBatch& batch);
  absl::Status OnWeightsAck(ActorState* actor, uint64_t version);
  // Answers a Hello of another protocol version with a Refusal, so that the
  // actor learns why instead of timing out.
  absl::Status RefuseOtherProtocol(const RawMessage& raw);
  absl::Status SendTo(const std::string& peer, const proto::Envelope& envelope);
  absl::Status SendWeights(const std::string& peer, ActorState* actor);
  absl::Status Publish();
  absl::Status TrainAsync();
  // Adds training work to the learner's counts and, for a modeled budget,
  // charges it.
  void CountTraining(int64_t updates, int64_t samples, int64_t calls);
  // Takes a peer's counts; a modeled budget charges them when `charge`.
  void TakeCounts(ActorState* actor, const OperationCounts& counts,
                  bool charge);
  bool modeled() const { return config_.budget_kind == BudgetKind::kModeled; }
  bool AsyncWorkDue() const;
  void BeginFinishing(const std::string& reason);
  absl::Status MaybeCheckpoint();
  absl::Status WriteProgress(State state);
  absl::Status WriteReport();
  Json BudgetJson(double elapsed) const;
  proto::Envelope StartMessage() const;

  const ExperimentConfig& config_;
  const LearnerOptions& options_;
  absl::FunctionRef<bool()> interrupted_;
  Clock* clock_;
  TimeLedger ledger_;
  GlobalBudget budget_;
  Schedule schedule_;
  ReplayBuffer buffer_;
  ReplayComposition replay_composition_;
  std::mt19937_64 rng_;

  WireShape shape_;
  std::optional<PolicyValueNetwork> network_;
  std::unique_ptr<Trainer> trainer_;
  std::unique_ptr<Socket> socket_;
  std::unique_ptr<RunRecorder> recorder_;
  std::optional<CostProfile> profile_;  // modeled budgets
  ChargeRates rates_;                   // the profile's, for this run
  OperationCounts counts_;              // the learner's own training

  State state_ = State::kWaitingForActors;
  std::map<std::string, ActorState> actors_;  // by routing id
  uint64_t weights_version_ = 0;
  proto::Envelope weights_message_;  // the newest weights, encoded once
  double updates_per_sample_ = 0.0;
  int64_t updates_ = 0;
  int64_t updates_at_publish_ = 0;
  LossMeans losses_since_publish_;
  int64_t samples_received_ = 0;
  int64_t samples_accepted_ = 0;
  int64_t samples_dropped_ = 0;
  int64_t bad_messages_ = 0;
  int64_t episodes_ = 0;
  int64_t unfinished_episodes_ = 0;
  int64_t real_steps_ = 0;
  int64_t traces_ = 0;
  std::deque<double> recent_returns_;
  std::vector<std::pair<double, double>> finished_returns_;  // (time, return)
  double next_checkpoint_ = 0.0;
  double next_progress_ = 0.0;
  double finishing_since_ = 0.0;
  double final_used_ = 0.0;
  bool interrupted_run_ = false;
};

absl::Status LearnerSession::Setup() {
  PONDER_ASSIGN_OR_RETURN(shape_, WireShape::For(config_));
  PONDER_ASSIGN_OR_RETURN(
      PolicyValueNetwork network,
      PolicyValueNetwork::Create(shape_.network, config_.seed));
  network_.emplace(std::move(network));
  TrainerOptions trainer_options;
  trainer_options.learning_rate = static_cast<float>(config_.learning_rate);
  trainer_options.adam_epsilon = static_cast<float>(config_.adam_epsilon);
  trainer_options.max_global_norm = static_cast<float>(config_.max_global_norm);
  PONDER_RETURN_IF_ERROR(trainer_options.Validate());
  trainer_ = std::make_unique<Trainer>(trainer_options, &*network_);
  updates_per_sample_ =
      config_.ResolvedUpdatesPerSample(shape_.max_episode_steps);
  if (modeled()) {
    PONDER_ASSIGN_OR_RETURN(profile_, CostProfile::Load(config_.cost_profile));
    rates_ = profile_->RatesFor(config_.env.name,
                                Layout::For(shape_.network).ForwardFlops());
  }

  Json settings = config_.ToJson();
  settings.Set("updates_per_sample", updates_per_sample_);
  Json config_json = Json::Object();
  config_json.Set("settings", std::move(settings))
      .Set("settings_hash",
           absl::StrCat(absl::Hex(config_.SettingsHash(), absl::kZeroPad16)))
      .Set("cost_profile", profile_.has_value() ? profile_->json() : Json())
      .Set("network", shape_.network.ShapeString())
      .Set("parameter_count", shape_.parameter_count)
      .Set("build", Json::Object()
                        .Set("compiler", __VERSION__)
                        .Set("flags", build_info::kCompilerFlags)
                        .Set("build_type", build_info::kBuildType)
                        .Set("git_revision", build_info::kGitRevision)
#ifdef NDEBUG
                        .Set("assertions", false)
#else
                        .Set("assertions", true)
#endif
               )
      .Set("versions",
           Json::Object()
               .Set("ponder", build_info::kVersion)
               .Set("protocol",
                    static_cast<int>(proto::PROTOCOL_VERSION_CURRENT))
               .Set("protobuf", GOOGLE_PROTOBUF_VERSION)
               .Set("zeromq",
                    absl::StrCat(ZMQ_VERSION_MAJOR, ".", ZMQ_VERSION_MINOR, ".",
                                 ZMQ_VERSION_PATCH)));
  // Bind first: a taken port then leaves no half-made run directory.
  PONDER_ASSIGN_OR_RETURN(socket_,
                          Socket::Bind(options_.bind, shape_.socket_max_bytes));
  PONDER_ASSIGN_OR_RETURN(recorder_,
                          RunRecorder::Open(options_.out_dir, config_json));
  // What a "*" port resolved to, for `ponder run` to start its actors on.
  PONDER_RETURN_IF_ERROR(WriteFileAtomically(recorder_->PathOf("endpoint"),
                                             socket_->endpoint() + "\n"));
  weights_message_ = MakeEnvelope([&](proto::Envelope* e) {
    *e->mutable_weights() = ToProto(network_->parameters(), weights_version_);
  });
  Log(kWho, absl::StrCat("listening on ", socket_->endpoint(), ", waiting for ",
                         config_.actors, " actor(s); ", config_.env.Canonical(),
                         " n_mcts=", config_.n_mcts, " budget ",
                         config_.budget_seconds, " s ",
                         BudgetKindName(config_.budget_kind), ", schedule ",
                         ScheduleName(schedule_)));
  return WriteProgress(state_);
}

absl::Status LearnerSession::SendTo(const std::string& peer,
                                    const proto::Envelope& envelope) {
  absl::Status status = socket_->SendTo(peer, envelope);
  auto actor = actors_.find(peer);
  // Actors leave on their own at a wall deadline; only an unexpected loss
  // is worth a line.
  const bool expected = state_ == State::kFinishing ||
                        (actor != actors_.end() && actor->second.final_report);
  if (!status.ok() && !expected) {
    // A vanished actor is not fatal: it may come back with a new Hello.
    Log(kWho, absl::StrCat("could not send to ", peer, ": ", status.message()));
  }
  return absl::OkStatus();
}

proto::Envelope LearnerSession::StartMessage() const {
  return MakeEnvelope([&](proto::Envelope* e) {
    e->mutable_start()->set_budget_kind(BudgetKindName(config_.budget_kind));
    e->mutable_start()->set_remaining_seconds(budget_.Remaining());
    if (modeled()) ToProto(rates_, e->mutable_start()->mutable_rates());
  });
}

absl::Status LearnerSession::SendWeights(const std::string& peer,
                                         ActorState* actor) {
  if (actor->weights_in_flight || actor->final_report) return absl::OkStatus();
  if (actor->acked_version.has_value() &&
      *actor->acked_version >= weights_version_) {
    return absl::OkStatus();
  }
  actor->weights_in_flight = true;
  return SendTo(peer, weights_message_);
}

absl::Status LearnerSession::OnHello(const std::string& peer,
                                     const proto::Hello& hello) {
  auto known = actors_.find(peer);
  if (known == actors_.end()) {
    std::string refusal;
    std::string setting;
    if (hello.settings_hash() != config_.SettingsHash()) {
      std::optional<SettingDifference> diff = FirstDifference(
          config_.AgreedSettings(), FromProto(hello.settings()));
      setting = diff.has_value() ? diff->name : "settings_hash";
      refusal = diff.has_value()
                    ? absl::StrCat("setting ", diff->name,
                                   " differs: the learner has '", diff->mine,
                                   "', the actor has '", diff->theirs, "'")
                    : "the settings hash differs";
    }
    if (!refusal.empty()) {
      Log(kWho, absl::StrCat("refused ", hello.actor_name(), ": ", refusal));
      return SendTo(peer, MakeEnvelope([&](proto::Envelope* e) {
                      e->mutable_refusal()->set_reason(refusal);
                      e->mutable_refusal()->set_setting(setting);
                    }));
    }
    ActorState actor;
    actor.index = static_cast<int>(actors_.size());
    actor.name = absl::StrCat("actor-", actor.index);
    known = actors_.emplace(peer, std::move(actor)).first;
    Log(kWho, absl::StrCat("welcomed ", hello.actor_name(), " as ",
                           known->second.name));
  }
  ActorState& actor = known->second;
  PONDER_RETURN_IF_ERROR(
      SendTo(peer, MakeEnvelope([&](proto::Envelope* e) {
               proto::Welcome* w = e->mutable_welcome();
               w->set_actor_index(actor.index);
               w->set_schedule(ScheduleName(schedule_));
               w->set_observation_size(shape_.network.observation_size);
               w->set_num_actions(shape_.network.num_actions);
               w->set_parameter_count(shape_.parameter_count);
             })));
  // A repeated Hello means the first answer may be lost: resend everything.
  actor.weights_in_flight = false;
  PONDER_RETURN_IF_ERROR(SendWeights(peer, &actor));
  if (state_ == State::kRunning)
    PONDER_RETURN_IF_ERROR(SendTo(peer, StartMessage()));
  if (state_ == State::kFinishing) {
    PONDER_RETURN_IF_ERROR(SendTo(peer, MakeEnvelope([](proto::Envelope* e) {
                                    e->mutable_stop()->set_reason(
                                        "the run is ending");
                                  })));
  }
  return absl::OkStatus();
}

absl::Status LearnerSession::RefuseOtherProtocol(const RawMessage& raw) {
  proto::Envelope hello;
  if (!raw.well_formed || !hello.ParseFromString(raw.payload) ||
      !hello.has_hello() ||
      hello.protocol_version() == proto::PROTOCOL_VERSION_CURRENT) {
    return absl::OkStatus();
  }
  const std::string reason = absl::StrCat(
      "protocol version ", hello.protocol_version(), ", the learner speaks ",
      static_cast<int>(proto::PROTOCOL_VERSION_CURRENT));
  Log(kWho, absl::StrCat("refused ", hello.hello().actor_name(), ": ", reason));
  return SendTo(raw.peer, MakeEnvelope([&](proto::Envelope* e) {
                  e->mutable_refusal()->set_reason(reason);
                  e->mutable_refusal()->set_setting("protocol_version");
                }));
}

absl::Status LearnerSession::OnWeightsAck(ActorState* actor, uint64_t version) {
  actor->weights_in_flight = false;
  if (!actor->acked_version.has_value() || version > *actor->acked_version) {
    actor->acked_version = version;
  }
  return absl::OkStatus();
}

absl::Status LearnerSession::Publish() {
  ++weights_version_;
  {
    LedgerScope scope(&ledger_, TimeCategory::kMessaging);
    weights_message_ = MakeEnvelope([&](proto::Envelope* e) {
      *e->mutable_weights() = ToProto(network_->parameters(), weights_version_);
    });
    for (auto& [peer, actor] : actors_) {
      PONDER_RETURN_IF_ERROR(SendWeights(peer, &actor));
    }
  }
  LearnerRow row;
  row.time_s = budget_.Used();
  row.updates = updates_;
  row.loss = losses_since_publish_.Mean(losses_since_publish_.loss);
  row.value_loss = losses_since_publish_.Mean(losses_since_publish_.value_loss);
  row.policy_loss =
      losses_since_publish_.Mean(losses_since_publish_.policy_loss);
  row.buffer_size = buffer_.size();
  row.weights_version = weights_version_;
  row.samples_received = samples_received_;
  row.samples_dropped = samples_dropped_;
  losses_since_publish_ = LossMeans();
  updates_at_publish_ = updates_;
  return recorder_->AppendLearner(row);
}

absl::Status LearnerSession::OnSamples(ActorState* actor,
                                       const proto::SampleBatch& batch) {
  if (batch.sequence() <= actor->last_sequence) {
    // A duplicate (never expected from a DEALER, but harmless): ack again.
    return absl::OkStatus();
  }
  actor->last_sequence = batch.sequence();
  TakeCounts(actor, FromProto(batch.counts()), /*charge=*/true);
  std::vector<Sample> episode;
  episode.reserve(batch.samples_size());
  int64_t dropped = 0;
  for (const proto::Sample& sample : batch.samples()) {
    traces_ += sample.traces();
    if (schedule_ == Schedule::kAsync &&
        sample.weights_version() + config_.max_weights_lag < weights_version_) {
      ++dropped;
      continue;
    }
    episode.push_back(FromProto(sample));
    buffer_.Add(episode.back());
  }
  replay_composition_.Add(static_cast<int64_t>(episode.size()),
                          batch.result().terminated());
  samples_received_ += batch.samples_size();
  samples_accepted_ += static_cast<int64_t>(episode.size());
  samples_dropped_ += dropped;
  real_steps_ += batch.samples_size();
  const proto::EpisodeResult& result = batch.result();
  const double time_s = budget_.Used();
  if (result.finished() && state_ != State::kWaitingForActors) {
    ++episodes_;
    recent_returns_.push_back(result.total_return());
    if (recent_returns_.size() > kRecentEpisodes) recent_returns_.pop_front();
    finished_returns_.emplace_back(time_s, result.total_return());
    EpisodeRow row;
    row.time_s = time_s;
    row.actor = actor->name;
    row.episode = batch.episode();
    row.total_return = result.total_return();
    row.length = result.length();
    row.traces_per_step = result.traces_per_step();
    row.weights_version_first = result.weights_version_first();
    row.weights_version_last = result.weights_version_last();
    row.mean_depth = result.mean_depth();
    row.terminated = result.terminated();
    row.value_bias = result.value_bias();
    row.value_abs_error = result.value_abs_error();
    row.policy_entropy = result.policy_entropy();
    row.sigma = result.sigma();
    row.nu = result.nu();
    row.exploration_c = result.exploration_c();
    row.replay_terminated_share = replay_composition_.TerminatedShare();
    PONDER_RETURN_IF_ERROR(recorder_->AppendEpisode(row));
  } else {
    ++unfinished_episodes_;
  }
  if (schedule_ == Schedule::kSync && result.finished() &&
      state_ == State::kRunning && !budget_.Exhausted()) {
    TrainingPassReport report;
    {
      LedgerScope scope(&ledger_, TimeCategory::kLearn);
      TrainingPassOptions pass;
      pass.batch_size = config_.batch_size;
      PONDER_ASSIGN_OR_RETURN(
          report, RunEpisodeTrainingPass(pass, buffer_, episode, trainer_.get(),
                                         &rng_));
    }
    CountTraining(report.updates, report.samples, report.calls);
    losses_since_publish_.Add(report.mean_loss, report.mean_value_loss,
                              report.mean_policy_loss, report.updates);
    PONDER_RETURN_IF_ERROR(Publish());
  }
  return absl::OkStatus();
}

void LearnerSession::CountTraining(int64_t updates, int64_t samples,
                                   int64_t calls) {
  updates_ += updates;
  counts_.updates += updates;
  counts_.update_samples += samples;
  counts_.training_calls += calls;
  if (modeled()) budget_.SetOwnModeled(rates_.Seconds(counts_));
}

void LearnerSession::TakeCounts(ActorState* actor,
                                const OperationCounts& counts, bool charge) {
  actor->counts = counts;
  if (charge && modeled()) {
    budget_.ReportPeer(actor->index, rates_.Seconds(counts));
  }
}

bool LearnerSession::AsyncWorkDue() const {
  return schedule_ == Schedule::kAsync && state_ == State::kRunning &&
         buffer_.size() >= static_cast<size_t>(config_.batch_size) &&
         static_cast<double>(updates_) <
             updates_per_sample_ * static_cast<double>(samples_accepted_);
}

absl::Status LearnerSession::TrainAsync() {
  LedgerScope scope(&ledger_, TimeCategory::kLearn);
  std::vector<const Sample*> batch(config_.batch_size);
  std::uniform_int_distribution<size_t> pick(0, buffer_.size() - 1);
  for (int i = 0; i < options_.updates_per_poll && AsyncWorkDue(); ++i) {
    for (const Sample*& sample : batch) sample = &buffer_.at(pick(rng_));
    PONDER_ASSIGN_OR_RETURN(TrainStepReport report, trainer_->Step(batch));
    CountTraining(1, config_.batch_size, i == 0 ? 1 : 0);
    losses_since_publish_.Add(report.loss, report.value_loss,
                              report.policy_loss, 1);
    if (updates_ - updates_at_publish_ >= config_.publish_every) {
      PONDER_RETURN_IF_ERROR(Publish());
    }
  }
  return absl::OkStatus();
}

absl::Status LearnerSession::Handle(const RawMessage& raw) {
  absl::StatusOr<proto::Envelope> envelope =
      raw.well_formed ? DecodeEnvelope(raw.payload, shape_, Receiver::kLearner)
                      : absl::InvalidArgumentError("message of several frames");
  auto known = actors_.find(raw.peer);
  if (envelope.ok() && known == actors_.end() &&
      envelope->body_case() != proto::Envelope::kHello &&
      envelope->body_case() != proto::Envelope::kPing) {
    envelope = absl::InvalidArgumentError(
        "a message from a peer that has not said Hello");
  } else if (envelope.ok() && envelope->has_sample_batch() &&
             envelope->sample_batch().actor_index() != known->second.index) {
    envelope = absl::InvalidArgumentError(
        absl::StrCat("samples claiming to come from actor ",
                     envelope->sample_batch().actor_index(), " sent by ",
                     known->second.name));
  }
  if (!envelope.ok()) {
    ++bad_messages_;
    Log(kWho, absl::StrCat("dropped a bad message (", bad_messages_,
                           " so far): ", envelope.status().message()));
    return RefuseOtherProtocol(raw);
  }
  ActorState* actor = known == actors_.end() ? nullptr : &known->second;
  switch (envelope->body_case()) {
    case proto::Envelope::kHello:
      return OnHello(raw.peer, envelope->hello());
    case proto::Envelope::kSampleBatch: {
      PONDER_RETURN_IF_ERROR(OnSamples(actor, envelope->sample_batch()));
      return SendTo(
          raw.peer, MakeEnvelope([&](proto::Envelope* e) {
            e->mutable_sample_ack()->set_sequence(
                envelope->sample_batch().sequence());
            e->mutable_sample_ack()->set_weights_version(weights_version_);
            e->mutable_sample_ack()->set_remaining_seconds(budget_.Remaining());
          }));
    }
    case proto::Envelope::kWeightsAck:
      PONDER_RETURN_IF_ERROR(
          OnWeightsAck(actor, envelope->weights_ack().version()));
      return SendWeights(raw.peer, actor);
    case proto::Envelope::kLedgerReport: {
      const proto::LedgerReport& report = envelope->ledger_report();
      actor->ledger.wall = FromProto(report.wall());
      actor->ledger.cpu = FromProto(report.cpu());
      actor->bad_messages = report.bad_messages();
      if (config_.budget_kind == BudgetKind::kCpu) {
        budget_.ReportPeer(actor->index, actor->ledger.cpu.Total());
      }
      // A modeled budget charges an actor at its batches and its final
      // report only: those are deterministic points, so a sync run stops at
      // the same place however its periodic reports are timed.
      TakeCounts(actor, FromProto(report.counts()), report.final());
      if (report.final() && !actor->final_report) {
        actor->final_report = true;
        Log(kWho, absl::StrCat(actor->name, " has stopped"));
      }
      return absl::OkStatus();
    }
    case proto::Envelope::kPing:
      return SendTo(raw.peer, MakeEnvelope([&](proto::Envelope* e) {
                      proto::Pong* pong = e->mutable_pong();
                      pong->set_nonce(envelope->ping().nonce());
                      pong->set_state(StateName(state_));
                      pong->set_actors_joined(static_cast<int>(actors_.size()));
                      pong->set_actors_expected(config_.actors);
                      pong->set_time_s(budget_.Used());
                      pong->set_budget_s(config_.budget_seconds);
                      pong->set_weights_version(weights_version_);
                      pong->set_episodes(episodes_);
                    }));
    default:
      return absl::OkStatus();  // validation admits nothing else
  }
}

void LearnerSession::BeginFinishing(const std::string& reason) {
  if (state_ == State::kFinishing) return;
  Log(kWho, absl::StrCat("stopping: ", reason));
  state_ = State::kFinishing;
  finishing_since_ = clock_->WallSeconds();
  proto::Envelope stop = MakeEnvelope(
      [&](proto::Envelope* e) { e->mutable_stop()->set_reason(reason); });
  for (const auto& [peer, actor] : actors_) {
    if (!actor.final_report) SendTo(peer, stop).IgnoreError();
  }
}

absl::Status LearnerSession::MaybeCheckpoint() {
  if (state_ != State::kRunning || budget_.Used() < next_checkpoint_) {
    return absl::OkStatus();
  }
  const double every = config_.ResolvedCheckpointEvery();
  const int64_t seconds = std::llround(next_checkpoint_);
  next_checkpoint_ += every;
  if (seconds <= 0) return absl::OkStatus();
  LedgerScope scope(&ledger_, TimeCategory::kOther);
  const std::string stem = absl::StrCat("checkpoints/t", seconds);
  PONDER_RETURN_IF_ERROR(
      trainer_->SaveCheckpoint(recorder_->PathOf(stem + ".bin")));
  return recorder_->WriteStates(stem + ".states.csv", buffer_);
}

absl::Status LearnerSession::WriteProgress(State state) {
  double recent = 0.0;
  for (double r : recent_returns_) recent += r;
  const double used = std::max(budget_.Used(), 1e-9);
  Json progress = Json::Object();
  progress.Set("time_s", budget_.Used())
      .Set("budget_s", config_.budget_seconds)
      .Set("budget_kind", BudgetKindName(config_.budget_kind))
      .Set("episodes", episodes_)
      .Set("recent_mean_return",
           recent_returns_.empty()
               ? Json()
               : Json(recent / static_cast<double>(recent_returns_.size())))
      .Set("traces_per_s", budget_.started() ? traces_ / used : 0.0)
      .Set("updates_per_s", budget_.started() ? updates_ / used : 0.0)
      .Set("weights_version", weights_version_)
      .Set("actors_joined", static_cast<int64_t>(actors_.size()))
      .Set("actors_expected", config_.actors)
      .Set("state", StateName(state));
  return recorder_->WriteJson("progress.json", progress);
}

Json LearnerSession::BudgetJson(double elapsed) const {
  Json processes = Json::Array();
  LedgerTotals total;
  CategorySeconds total_modeled;
  OperationCounts total_counts;
  auto add = [&](const std::string& name, const LedgerTotals& ledger,
                 const OperationCounts& counts) {
    Json process = Json::Object();
    process.Set("name", name)
        .Set("wall", ledger.wall.ToJson())
        .Set("cpu", ledger.cpu.ToJson());
    if (modeled()) process.Set("modeled", rates_.Charge(counts).ToJson());
    process.Set("operations", OperationCountsJson(counts));
    processes.Append(std::move(process));
    total.wall += ledger.wall;
    total.cpu += ledger.cpu;
    total_modeled += rates_.Charge(counts);
    total_counts += counts;
  };
  add("learner", ledger_.Totals(), counts_);
  std::vector<const ActorState*> ordered;
  for (const auto& [peer, actor] : actors_) ordered.push_back(&actor);
  std::sort(ordered.begin(), ordered.end(),
            [](const ActorState* a, const ActorState* b) {
              return a->index < b->index;
            });
  for (const ActorState* actor : ordered) {
    add(actor->name, actor->ledger, actor->counts);
  }
  Json totals = Json::Object();
  totals.Set("wall", total.wall.ToJson()).Set("cpu", total.cpu.ToJson());
  if (modeled()) totals.Set("modeled", total_modeled.ToJson());
  totals.Set("operations", OperationCountsJson(total_counts));
  Json budget = Json::Object();
  budget.Set("kind", BudgetKindName(config_.budget_kind));
  if (modeled()) {
    budget.Set("cost_profile", profile_->name())
        .Set("budget_check", BudgetCheckName(rates_.check));
  }
  return budget.Set("budget_s", config_.budget_seconds)
      .Set("elapsed_s", elapsed)
      .Set("overshoot_s", std::max(0.0, elapsed - config_.budget_seconds))
      .Set("processes", std::move(processes))
      .Set("total", std::move(totals));
}

absl::Status LearnerSession::WriteReport() {
  PONDER_RETURN_IF_ERROR(
      trainer_->SaveCheckpoint(recorder_->PathOf("checkpoint.bin")));
  const double elapsed = final_used_;
  PONDER_RETURN_IF_ERROR(
      recorder_->WriteJson("budget.json", BudgetJson(elapsed)));
  const double window_start = (1.0 - kFinalWindow) * config_.budget_seconds;
  double window_sum = 0.0;
  int64_t window_count = 0;
  for (const auto& [time_s, total_return] : finished_returns_) {
    if (time_s >= window_start) {
      window_sum += total_return;
      ++window_count;
    }
  }
  int64_t bad = bad_messages_;
  for (const auto& [peer, actor] : actors_) bad += actor.bad_messages;
  Json summary = Json::Object();
  summary.Set("env", config_.env.Canonical())
      .Set("n_mcts", config_.n_mcts)
      .Set("seed", config_.seed)
      .Set("schedule", ScheduleName(schedule_))
      .Set("budget_s", config_.budget_seconds)
      .Set("budget_kind", BudgetKindName(config_.budget_kind))
      .Set("cost_profile", modeled() ? Json(profile_->name()) : Json())
      .Set("final_performance",
           window_count > 0 ? Json(window_sum / window_count) : Json())
      .Set("final_window_episodes", window_count)
      .Set("episodes", episodes_)
      .Set("unfinished_episodes", unfinished_episodes_)
      .Set("real_steps", real_steps_)
      .Set("traces", traces_)
      .Set("updates", updates_)
      .Set("weights_version", weights_version_)
      .Set("samples_received", samples_received_)
      .Set("samples_dropped", samples_dropped_)
      .Set("bad_messages", bad)
      .Set("overshoot_s", std::max(0.0, elapsed - config_.budget_seconds))
      .Set("finished", !interrupted_run_ && budget_.started());
  PONDER_RETURN_IF_ERROR(recorder_->WriteJson("summary.json", summary));
  return WriteProgress(State::kDone);
}

absl::Status LearnerSession::Step() {
  const bool work = AsyncWorkDue();
  double wait = work ? 0.0 : 0.005;
  for (int handled = 0; handled < 64; ++handled) {
    absl::StatusOr<std::optional<RawMessage>> message;
    {
      LedgerScope scope(&ledger_, wait > 0.0 ? TimeCategory::kWaiting
                                             : TimeCategory::kMessaging);
      message = socket_->Receive(wait);
    }
    PONDER_RETURN_IF_ERROR(message.status());
    if (!message->has_value()) break;
    {
      LedgerScope scope(&ledger_, TimeCategory::kMessaging);
      PONDER_RETURN_IF_ERROR(Handle(**message));
    }
    wait = 0.0;
  }
  if (interrupted_() && state_ != State::kFinishing) {
    interrupted_run_ = true;
    BeginFinishing("interrupted by a signal");
  }
  if (state_ == State::kWaitingForActors) {
    int ready = 0;
    for (const auto& [peer, actor] : actors_) {
      ready += actor.acked_version.has_value() ? 1 : 0;
    }
    if (ready >= config_.actors) {
      budget_.Start();
      ledger_.Restart();
      state_ = State::kRunning;
      next_checkpoint_ = config_.ResolvedCheckpointEvery();
      Log(kWho, "all actors hold weights: the budget starts");
      const proto::Envelope start = StartMessage();
      for (const auto& [peer, actor] : actors_) {
        PONDER_RETURN_IF_ERROR(SendTo(peer, start));
      }
    }
  }
  if (state_ == State::kRunning) {
    if (AsyncWorkDue()) PONDER_RETURN_IF_ERROR(TrainAsync());
    PONDER_RETURN_IF_ERROR(MaybeCheckpoint());
    if (budget_.Exhausted()) BeginFinishing("the budget is spent");
  }
  const double now = clock_->WallSeconds();
  if (now >= next_progress_) {
    next_progress_ = now + options_.progress_every_s;
    LedgerScope scope(&ledger_, TimeCategory::kOther);
    PONDER_RETURN_IF_ERROR(WriteProgress(state_));
  }
  if (state_ == State::kFinishing) {
    bool all_final = true;
    for (const auto& [peer, actor] : actors_) all_final &= actor.final_report;
    if (all_final || now - finishing_since_ > options_.stop_grace_s) {
      if (!all_final) Log(kWho, "some actors did not report before the grace");
      final_used_ = budget_.Used();
      state_ = State::kDone;
    }
  }
  return absl::OkStatus();
}

absl::Status LearnerSession::Run() {
  PONDER_RETURN_IF_ERROR(Setup());
  while (state_ != State::kDone) {
    absl::Status status = Step();
    if (!status.ok()) {
      Log(kWho, absl::StrCat("failed: ", status.message()));
      recorder_
          ->WriteJson("progress.json", Json::Object().Set("state", "failed"))
          .IgnoreError();
      return status;
    }
  }
  PONDER_RETURN_IF_ERROR(WriteReport());
  Log(kWho,
      absl::StrCat(
          "done: ", episodes_, " episodes, ", updates_,
          " updates, weights version ", weights_version_, ", overshoot ",
          std::max(0.0, final_used_ - config_.budget_seconds), " s, ",
          bad_messages_, " bad messages; ",
          absl::StrFormat("%.3f", static_cast<double>(updates_) /
                                      std::max<int64_t>(samples_accepted_, 1)),
          " updates per sample (async target ",
          absl::StrFormat("%.3f", updates_per_sample_), ")"));
  return absl::OkStatus();
}

}  // namespace

absl::Status RunLearner(const ExperimentConfig& config,
                        const LearnerOptions& options,
                        absl::FunctionRef<bool()> interrupted) {
  LearnerSession session(config, options, interrupted);
  return session.Run();
}

}  // namespace ponder
