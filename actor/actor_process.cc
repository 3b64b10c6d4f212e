#include "actor/actor_process.h"

#include <unistd.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "actor/episode_environments.h"
#include "actor/episode_player.h"
#include "actor/episode_targets.h"
#include "common/clock.h"
#include "common/global_budget.h"
#include "common/log.h"
#include "common/operation_counts.h"
#include "common/seed_mix.h"
#include "common/status_macros.h"
#include "common/time_ledger.h"
#include "costs/cost_profile.h"
#include "mcts/planning_budget.h"
#include "net/network.h"
#include "transport/convert.h"
#include "transport/socket.h"
#include "transport/validation.h"
#include "transport/wire_shape.h"

namespace ponder {
namespace {

class ActorSession {
 public:
  ActorSession(const ExperimentConfig& config, const ActorOptions& options,
               absl::FunctionRef<bool()> interrupted)
      : config_(config),
        options_(options),
        interrupted_(interrupted),
        clock_(RealClock::Get()),
        ledger_(clock_),
        name_(options.name.empty() ? DefaultActorName() : options.name) {}

  absl::Status Run();

 private:
  absl::Status Setup();
  absl::Status Handshake();
  absl::Status AwaitStart();
  absl::Status PlayEpisodes();
  void Finish();

  // Handles every message that arrives within `timeout_s` (the first wait
  // may block; the rest are drained without waiting). Pings a quiet learner
  // and fails once it has been silent for learner_timeout_s.
  absl::Status Pump(double timeout_s);
  absl::Status Handle(const RawMessage& message);
  absl::Status Send(const proto::Envelope& envelope);
  void Charge(std::optional<LedgerScope>* scope, TimeCategory category);
  absl::Status ApplyNewestWeights();
  absl::Status SendLedger(bool final);
  // Called by the search before every trace.
  bool ShouldStop();
  bool Stopping() const {
    return stop_ || interrupted_() || deadline_.Passed() ||
           (rates_.has_value() && rates_->check == BudgetCheck::kEveryCharge &&
            ModeledSpent());
  }
  // Whether this actor's modeled charges have used up what the learner last
  // said was left (never, for other budget kinds).
  bool ModeledSpent() const {
    return rates_.has_value() &&
           rates_->Seconds(player_->counts()) >= modeled_limit_;
  }
  std::string Who() const { return absl::StrCat("actor ", name_); }

  const ExperimentConfig& config_;
  const ActorOptions& options_;
  absl::FunctionRef<bool()> interrupted_;
  Clock* clock_;
  TimeLedger ledger_;
  std::string name_;

  WireShape shape_;
  std::unique_ptr<Socket> socket_;
  EpisodeEnvironments envs_;
  std::optional<PolicyValueNetwork> network_;
  std::unique_ptr<FixedBudget> budget_;
  std::unique_ptr<EpisodePlayer> player_;

  std::optional<proto::Welcome> welcome_;
  std::optional<proto::Weights> newest_weights_;
  std::optional<uint64_t> held_version_;
  uint64_t required_version_ = 0;  // sync: play on once holding this
  bool started_ = false;
  bool stop_ = false;
  std::string stop_reason_;
  Deadline deadline_;
  // Modeled budgets: the learner's price list, and the modeled seconds of
  // this actor's own counts at which the budget the learner last reported
  // runs out.
  std::optional<ChargeRates> rates_;
  double modeled_limit_ = 0.0;
  // Unacknowledged batches -> this actor's modeled seconds when sent.
  std::map<uint64_t, double> unacked_;
  uint64_t next_sequence_ = 1;
  int64_t bad_messages_ = 0;
  double last_heard_ = 0.0;
  double last_ping_ = 0.0;
  double next_poll_ = 0.0;
  double next_report_ = 0.0;
  bool in_play_ = false;
  double poll_seconds_ = 0.0;  // messaging time spent inside the search
  absl::Status play_error_;
};

absl::Status ActorSession::Run() {
  PONDER_RETURN_IF_ERROR(Setup());
  PONDER_RETURN_IF_ERROR(Handshake());
  PONDER_RETURN_IF_ERROR(AwaitStart());
  absl::Status status = PlayEpisodes();
  Finish();
  return status;
}

absl::Status ActorSession::Setup() {
  PONDER_ASSIGN_OR_RETURN(shape_, WireShape::For(config_));
  PONDER_ASSIGN_OR_RETURN(envs_, MakeEpisodeEnvironments(config_.env));
  // The learner's weights replace these before the first episode.
  PONDER_ASSIGN_OR_RETURN(PolicyValueNetwork network,
                          PolicyValueNetwork::Create(shape_.network, 0));
  network_.emplace(std::move(network));
  std::random_device entropy;
  const std::string identity = absl::StrCat(
      name_, "/",
      absl::Hex(static_cast<uint64_t>(entropy()) << 32 | entropy()));
  PONDER_ASSIGN_OR_RETURN(socket_, Socket::Connect(options_.connect, identity,
                                                   shape_.socket_max_bytes));
  return absl::OkStatus();
}

void ActorSession::Charge(std::optional<LedgerScope>* scope,
                          TimeCategory category) {
  // Inside the search ShouldStop() times the messaging itself, so that the
  // episode's interval can be split into plan, act and messaging at the end.
  if (!in_play_) scope->emplace(&ledger_, category);
}

absl::Status ActorSession::Send(const proto::Envelope& envelope) {
  std::optional<LedgerScope> scope;
  Charge(&scope, TimeCategory::kMessaging);
  return socket_->Send(envelope);
}

absl::Status ActorSession::Handshake() {
  proto::Envelope hello = MakeEnvelope([&](proto::Envelope* e) {
    proto::Hello* h = e->mutable_hello();
    h->set_actor_name(name_);
    h->set_env_name(config_.env.name);
    for (const auto& [key, value] : config_.env.options) {
      (*h->mutable_env_options())[key] = value;
    }
    h->set_settings_hash(config_.SettingsHash());
    ToProto(config_.AgreedSettings(), h->mutable_settings());
  });
  Log(Who(), absl::StrCat("connecting to ", options_.connect));
  const double give_up = clock_->WallSeconds() + options_.connect_timeout_s;
  double next_hello = 0.0;
  while (!welcome_.has_value()) {
    const double now = clock_->WallSeconds();
    if (now > give_up) {
      return absl::DeadlineExceededError(absl::StrCat(
          "no learner answered at --connect=", options_.connect, " within ",
          options_.connect_timeout_s, " s (--connect_timeout)"));
    }
    if (interrupted_()) return absl::CancelledError("interrupted");
    if (now >= next_hello) {
      // Hellos queue while the learner is absent; the learner answers a
      // repeated Hello from the same actor with the same Welcome.
      PONDER_RETURN_IF_ERROR(Send(hello));
      next_hello = now + 1.0;
    }
    last_heard_ = clock_->WallSeconds();  // no silence check before Welcome
    PONDER_RETURN_IF_ERROR(Pump(0.1));
  }
  name_ = absl::StrCat("actor-", welcome_->actor_index());
  Log(Who(), absl::StrCat("welcomed, schedule ", welcome_->schedule()));
  const uint64_t index = static_cast<uint64_t>(welcome_->actor_index());
  EpisodePlayerOptions player_options;
  player_options.time_limit = envs_.time_limit;
  player_options.mcts.argmax_action = config_.argmax_actions;
  player_options.exploration = {config_.c_start, config_.c_end,
                                config_.c_decay_steps};
  budget_ = std::make_unique<FixedBudget>(config_.n_mcts);
  // Actor `index` draws its search from stream 2 * index and its episode
  // resets from stream 2 * index + 1, so no two actors share a stream.
  player_ = std::make_unique<EpisodePlayer>(
      player_options, envs_.real.get(), envs_.model.get(), &*network_,
      budget_.get(), clock_, MixSeed(config_.seed, 2 * index));
  return absl::OkStatus();
}

absl::Status ActorSession::AwaitStart() {
  while (!started_ || !held_version_.has_value()) {
    if (stop_ || interrupted_()) return absl::OkStatus();
    PONDER_RETURN_IF_ERROR(Pump(0.05));
    PONDER_RETURN_IF_ERROR(ApplyNewestWeights());
  }
  return absl::OkStatus();
}

absl::Status ActorSession::ApplyNewestWeights() {
  if (!newest_weights_.has_value()) return absl::OkStatus();
  proto::Weights weights = std::move(*newest_weights_);
  newest_weights_.reset();
  if (held_version_.has_value() && weights.version() <= *held_version_) {
    return absl::OkStatus();
  }
  PONDER_RETURN_IF_ERROR(network_->SetParameters(FromProto(weights)));
  held_version_ = weights.version();
  return Send(MakeEnvelope([&](proto::Envelope* e) {
    e->mutable_weights_ack()->set_version(weights.version());
  }));
}

absl::Status ActorSession::Pump(double timeout_s) {
  double wait = timeout_s;
  while (true) {
    absl::StatusOr<std::optional<RawMessage>> message;
    {
      std::optional<LedgerScope> scope;
      Charge(&scope,
             wait > 0.0 ? TimeCategory::kWaiting : TimeCategory::kMessaging);
      message = socket_->Receive(wait);
    }
    PONDER_RETURN_IF_ERROR(message.status());
    if (!message->has_value()) break;
    std::optional<LedgerScope> scope;
    Charge(&scope, TimeCategory::kMessaging);
    PONDER_RETURN_IF_ERROR(Handle(**message));
    wait = 0.0;
  }
  const double now = clock_->WallSeconds();
  if (now - last_heard_ > options_.learner_timeout_s) {
    return absl::UnavailableError(absl::StrCat(
        "the learner at ", options_.connect, " has been silent for ",
        options_.learner_timeout_s, " s"));
  }
  if (now - last_heard_ > 1.0 && now - last_ping_ > 1.0) {
    last_ping_ = now;
    PONDER_RETURN_IF_ERROR(Send(MakeEnvelope(
        [](proto::Envelope* e) { e->mutable_ping()->set_nonce(1); })));
  }
  return absl::OkStatus();
}

absl::Status ActorSession::Handle(const RawMessage& raw) {
  absl::StatusOr<proto::Envelope> envelope =
      raw.well_formed ? DecodeEnvelope(raw.payload, shape_, Receiver::kActor)
                      : absl::InvalidArgumentError("message of several frames");
  if (!envelope.ok()) {
    ++bad_messages_;
    Log(Who(),
        absl::StrCat("dropped a bad message: ", envelope.status().message()));
    return absl::OkStatus();
  }
  last_heard_ = clock_->WallSeconds();
  switch (envelope->body_case()) {
    case proto::Envelope::kWelcome:
      if (!welcome_.has_value()) welcome_ = envelope->welcome();
      break;
    case proto::Envelope::kRefusal:
      return absl::FailedPreconditionError(absl::StrCat(
          "the learner refused this actor: ", envelope->refusal().reason()));
    case proto::Envelope::kWeights:
      if (!newest_weights_.has_value() ||
          envelope->weights().version() > newest_weights_->version()) {
        newest_weights_ = std::move(*envelope->mutable_weights());
      }
      break;
    case proto::Envelope::kSampleAck: {
      auto sent = unacked_.find(envelope->sample_ack().sequence());
      if (sent != unacked_.end()) {
        if (rates_.has_value()) {
          // The learner's figure counts this actor as of that batch.
          modeled_limit_ =
              sent->second + envelope->sample_ack().remaining_seconds();
        }
        unacked_.erase(sent);
      }
      required_version_ =
          std::max(required_version_, envelope->sample_ack().weights_version());
      break;
    }
    case proto::Envelope::kStart:
      if (!started_) {
        started_ = true;
        ledger_.Restart();
        if (envelope->start().budget_kind() == "wall") {
          deadline_ =
              Deadline::In(clock_, envelope->start().remaining_seconds());
        } else if (envelope->start().budget_kind() == "modeled") {
          // The player has not played yet, so its counts are the budget's.
          rates_ = FromProto(envelope->start().rates());
          modeled_limit_ = envelope->start().remaining_seconds();
        }
        Log(Who(), absl::StrCat("budget started, ",
                                envelope->start().remaining_seconds(),
                                " s remaining (",
                                envelope->start().budget_kind(), ")"));
      }
      break;
    case proto::Envelope::kStop:
      if (!stop_) {
        stop_ = true;
        stop_reason_ = envelope->stop().reason();
      }
      break;
    default:  // Pong: hearing from the learner is all it says.
      break;
  }
  return absl::OkStatus();
}

absl::Status ActorSession::SendLedger(bool final) {
  LedgerTotals totals = ledger_.Totals();
  return Send(MakeEnvelope([&](proto::Envelope* e) {
    proto::LedgerReport* report = e->mutable_ledger_report();
    ToProto(totals.wall, report->mutable_wall());
    ToProto(totals.cpu, report->mutable_cpu());
    if (player_ != nullptr) {
      ToProto(player_->counts(), report->mutable_counts());
    }
    report->set_final(final);
    report->set_bad_messages(bad_messages_);
  }));
}

bool ActorSession::ShouldStop() {
  if (Stopping()) return true;
  const double now = clock_->WallSeconds();
  if (now < next_poll_) return false;
  next_poll_ = now + options_.poll_every_s;
  absl::Status status = Pump(0.0);
  if (status.ok() && now >= next_report_) {
    next_report_ = now + (config_.budget_kind == BudgetKind::kCpu
                              ? options_.report_every_cpu_s
                              : options_.report_every_wall_s);
    status = SendLedger(false);
  }
  poll_seconds_ += clock_->WallSeconds() - now;
  if (!status.ok()) {
    play_error_ = status;
    return true;
  }
  return Stopping();
}

absl::Status ActorSession::PlayEpisodes() {
  const uint64_t index = static_cast<uint64_t>(welcome_->actor_index());
  const bool sync = welcome_->schedule() == "sync";
  int64_t total_steps = 0;
  for (int64_t episode = 0; !Stopping(); ++episode) {
    PONDER_RETURN_IF_ERROR(ApplyNewestWeights());
    // Sync: play on once the learner has acknowledged our last episode and
    // we hold the weights it trained on it. Any schedule: at most
    // max_unacked_batches in flight.
    while (
        !Stopping() &&
        ((sync && (!unacked_.empty() || *held_version_ < required_version_)) ||
         static_cast<int>(unacked_.size()) >= options_.max_unacked_batches)) {
      PONDER_RETURN_IF_ERROR(Pump(0.05));
      PONDER_RETURN_IF_ERROR(ApplyNewestWeights());
    }
    // A modeled budget checked only between episodes stops here.
    if (Stopping() || ModeledSpent()) break;
    ledger_.Switch(TimeCategory::kOther);
    poll_seconds_ = 0.0;
    const uint64_t version = *held_version_;
    const OperationCounts before = player_->counts();
    in_play_ = true;
    absl::StatusOr<EpisodeResult> result =
        player_->Play(MixSeed(config_.seed, 2 * index + 1) + episode,
                      total_steps, [this] { return ShouldStop(); });
    in_play_ = false;
    PONDER_RETURN_IF_ERROR(play_error_);
    PONDER_RETURN_IF_ERROR(result.status());
    // Diagnosed on the search's own targets, before any replacement.
    const EpisodeDiagnostics diagnostics = DiagnoseEpisode(result->steps);
    if (config_.return_value_targets && result->finished) {
      UseReturnsAsValueTargets(&result->steps);
    }
    CategorySeconds known;
    known[TimeCategory::kMessaging] = poll_seconds_;
    proto::Envelope batch_message;
    batch_message.set_protocol_version(proto::PROTOCOL_VERSION_CURRENT);
    proto::SampleBatch* batch = batch_message.mutable_sample_batch();
    batch->set_sequence(next_sequence_++);
    batch->set_episode(episode);
    batch->set_actor_index(welcome_->actor_index());
    int64_t traces = 0;
    for (size_t i = 0; i < result->steps.size(); ++i) {
      const StepRecord& step = result->steps[i];
      known[TimeCategory::kPlan] += step.plan_seconds;
      known[TimeCategory::kAct] += step.act_seconds;
      traces += step.traces;
      proto::Sample* sample = batch->add_samples();
      sample->mutable_observation()->Add(step.sample.observation.begin(),
                                         step.sample.observation.end());
      sample->mutable_policy()->Add(step.sample.policy.begin(),
                                    step.sample.policy.end());
      sample->set_value(step.sample.value);
      sample->set_step(static_cast<int>(i));
      sample->set_weights_version(version);
      sample->set_traces(step.traces);
      sample->set_plan_seconds(step.plan_seconds);
    }
    ledger_.ChargeSplit(known);
    const int length = static_cast<int>(result->steps.size());
    proto::EpisodeResult* summary = batch->mutable_result();
    summary->set_total_return(result->total_return);
    summary->set_length(length);
    summary->set_finished(result->finished);
    summary->set_traces_per_step(
        length > 0 ? static_cast<double>(traces) / length : 0.0);
    summary->set_weights_version_first(version);
    summary->set_weights_version_last(version);
    summary->set_terminated(result->terminated);
    summary->set_value_bias(diagnostics.value_bias);
    summary->set_value_abs_error(diagnostics.value_abs_error);
    summary->set_policy_entropy(diagnostics.policy_entropy);
    summary->set_sigma(result->normalization.sigma);
    summary->set_nu(result->normalization.nu);
    summary->set_exploration_c(result->exploration_c);
    const OperationCounts after = player_->counts();
    ToProto(after, batch->mutable_counts());
    if (after.traces > before.traces) {
      summary->set_mean_depth(
          static_cast<double>(after.path_steps - before.path_steps) /
          static_cast<double>(after.traces - before.traces));
    }
    unacked_[batch->sequence()] =
        rates_.has_value() ? rates_->Seconds(after) : 0.0;
    PONDER_RETURN_IF_ERROR(Send(batch_message));
    total_steps += length;
    if (!result->finished) break;
  }
  return absl::OkStatus();
}

void ActorSession::Finish() {
  const std::string why = stop_                ? "the learner's stop"
                          : interrupted_()     ? "a signal"
                          : deadline_.Passed() ? "the deadline"
                          : ModeledSpent()     ? "the modeled budget"
                                               : "an error";
  absl::Status status = SendLedger(/*final=*/true);
  // Give the last batch and report time to leave.
  socket_->SetLinger(2.0);
  Log(Who(), absl::StrCat(
                 "stopping on ", why,
                 status.ok() ? "" : absl::StrCat(" (", status.message(), ")")));
}

}  // namespace

std::string DefaultActorName() {
  char host[256] = {0};
  if (gethostname(host, sizeof(host) - 1) != 0) host[0] = '\0';
  return absl::StrCat(host[0] ? host : "actor", "-", getpid());
}

absl::Status RunActor(const ExperimentConfig& config,
                      const ActorOptions& options,
                      absl::FunctionRef<bool()> interrupted) {
  ActorSession session(config, options, interrupted);
  return session.Run();
}

}  // namespace ponder
