#include "actor/actor_process.h"

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "actor/episode_environments.h"
#include "actor/episode_player.h"
#include "actor/episode_targets.h"
#include "actor/learner_link.h"
#include "common/clock.h"
#include "common/log.h"
#include "common/operation_counts.h"
#include "common/rate_limited_log.h"
#include "common/seed_mix.h"
#include "common/status_macros.h"
#include "common/time_ledger.h"
#include "net/network.h"
#include "planning/planning_rule.h"
#include "planning/planning_rules.h"
#include "transport/convert.h"
#include "transport/sample_batch.h"
#include "transport/socket.h"
#include "transport/wire_shape.h"

namespace ponder {
namespace {

// Plays episodes while the link says the budget runs; the link owns the
// conversation with the learner.
class ActorSession {
 public:
  ActorSession(const ExperimentConfig& config, const ActorOptions& options,
               absl::FunctionRef<bool()> interrupted)
      : config_(config),
        options_(options),
        interrupted_(interrupted),
        clock_(RealClock::Get()),
        ledger_(clock_),
        clamp_log_(clock_),
        name_(options.name.empty() ? DefaultActorName() : options.name) {}

  absl::Status Run();

 private:
  absl::Status Setup();
  absl::Status MakePlayer();
  absl::Status AwaitStart();
  absl::Status PlayEpisodes();
  // The episode's message: its samples, summary and diagnostics.
  std::vector<proto::Envelope> EncodeEpisode(
      const EpisodeResult& result, const EpisodeDiagnostics& diagnostics,
      const OperationCounts& before);
  void Finish();

  absl::Status ApplyNewestWeights();
  // Called by the search before every trace.
  bool ShouldStop();
  bool Stopping() const {
    return link_->stopped() || interrupted_() || link_->deadline().Passed() ||
           (link_->rates().has_value() &&
            link_->rates()->check == BudgetCheck::kEveryCharge &&
            ModeledSpent());
  }
  // Whether this actor's modeled charges have used up what the learner last
  // said was left (never, for other budget kinds).
  bool ModeledSpent() const {
    return link_->rates().has_value() &&
           link_->rates()->Seconds(player_->counts()) >= link_->modeled_limit();
  }
  double ModeledSeconds() const {
    return link_->rates().has_value()
               ? link_->rates()->Seconds(player_->counts())
               : 0.0;
  }

  const ExperimentConfig& config_;
  const ActorOptions& options_;
  absl::FunctionRef<bool()> interrupted_;
  Clock* clock_;
  TimeLedger ledger_;
  RateLimitedLog clamp_log_;  // value targets clamped into the wire's bound
  std::string name_;

  WireShape shape_;
  std::unique_ptr<Socket> socket_;
  std::unique_ptr<LearnerLink> link_;
  EpisodeEnvironments envs_;
  std::optional<PolicyValueNetwork> network_;
  std::unique_ptr<PlanningRule> budget_;
  std::unique_ptr<EpisodePlayer> player_;

  std::optional<uint64_t> held_version_;
  uint64_t next_sequence_ = 1;
  double next_poll_ = 0.0;
  double next_report_ = 0.0;
  double poll_seconds_ = 0.0;  // messaging time spent inside the search
  absl::Status play_error_;
};

absl::Status ActorSession::Run() {
  PONDER_RETURN_IF_ERROR(Setup());
  PONDER_RETURN_IF_ERROR(link_->Handshake(name_, interrupted_));
  PONDER_RETURN_IF_ERROR(MakePlayer());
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
  PONDER_ASSIGN_OR_RETURN(
      socket_, Socket::Connect(options_.connect, identity,
                               shape_.socket_max_bytes, options_.security));
  LearnerLinkOptions link;
  link.connect = options_.connect;
  link.connect_timeout_s = options_.connect_timeout_s;
  link.learner_timeout_s = options_.learner_timeout_s;
  link_ = std::make_unique<LearnerLink>(link, config_, shape_, socket_.get(),
                                        clock_, &ledger_);
  return absl::OkStatus();
}

absl::Status ActorSession::MakePlayer() {
  name_ = absl::StrCat("actor-", link_->welcome().actor_index());
  const uint64_t index = static_cast<uint64_t>(link_->welcome().actor_index());
  EpisodePlayerOptions player_options;
  player_options.time_limit = envs_.time_limit;
  player_options.mcts.argmax_action = config_.argmax_actions;
  player_options.exploration = {config_.c_start, config_.c_end,
                                config_.c_decay_steps};
  PONDER_ASSIGN_OR_RETURN(budget_,
                          MakePlanningRule(config_.planning, config_.n_mcts,
                                           envs_.real->num_actions()));
  // Actor `index` draws its search from stream 2 * index and its episode
  // resets from stream 2 * index + 1, so no two actors share a stream.
  player_ = std::make_unique<EpisodePlayer>(
      player_options, envs_.real.get(), envs_.model.get(), &*network_,
      budget_.get(), clock_,
      PlayerSeeds{.search = MixSeed(config_.seed, 2 * index),
                  .reset = MixSeed(config_.seed, 2 * index + 1)});
  // A slot played before (this actor replaces one, or the run resumed)
  // continues where its play stands.
  if (link_->welcome().has_resume()) {
    const PlayerResumePoint point = FromProto(link_->welcome().resume());
    PONDER_RETURN_IF_ERROR(player_->Resume(point));
    Log(absl::StrCat("actor ", name_),
        absl::StrCat("continuing the slot's play at episode ",
                     point.next_episode));
  }
  return absl::OkStatus();
}

absl::Status ActorSession::AwaitStart() {
  while (!link_->started() || !held_version_.has_value()) {
    if (link_->stopped() || interrupted_()) return absl::OkStatus();
    PONDER_RETURN_IF_ERROR(link_->Pump(0.05));
    PONDER_RETURN_IF_ERROR(ApplyNewestWeights());
  }
  return absl::OkStatus();
}

absl::Status ActorSession::ApplyNewestWeights() {
  std::optional<proto::Weights> weights = link_->TakeNewestWeights();
  if (!weights.has_value() ||
      (held_version_.has_value() && weights->version() <= *held_version_)) {
    return absl::OkStatus();
  }
  PONDER_RETURN_IF_ERROR(network_->SetParameters(FromProto(*weights)));
  held_version_ = weights->version();
  return link_->AcknowledgeWeights(weights->version());
}

bool ActorSession::ShouldStop() {
  if (Stopping()) return true;
  const double now = clock_->WallSeconds();
  if (now < next_poll_) return false;
  next_poll_ = now + options_.poll_every_s;
  absl::Status status = link_->Pump(0.0, /*in_search=*/true);
  if (status.ok() && now >= next_report_) {
    next_report_ = now + (config_.budget_kind == BudgetKind::kCpu
                              ? options_.report_every_cpu_s
                              : options_.report_every_wall_s);
    status = link_->SendLedger(player_->counts(), /*final=*/false,
                               /*in_search=*/true);
  }
  poll_seconds_ += clock_->WallSeconds() - now;
  if (!status.ok()) {
    play_error_ = status;
    return true;
  }
  return Stopping();
}

std::vector<proto::Envelope> ActorSession::EncodeEpisode(
    const EpisodeResult& result, const EpisodeDiagnostics& diagnostics,
    const OperationCounts& before) {
  // Where the player stands now: after this episode.
  const PlayerResumePoint next = player_->resume_point();
  SampleBatchBuilder builder({.sequence = next_sequence_,
                              .episode = next.next_episode - 1,
                              .actor_index = link_->welcome().actor_index(),
                              .weights_version = *held_version_});
  for (const StepRecord& step : result.steps) {
    builder.AddSample(step.sample, step.traces);
  }
  proto::EpisodeResult* summary = builder.mutable_result();
  summary->set_total_return(result.total_return);
  summary->set_finished(result.finished);
  summary->set_terminated(result.terminated);
  summary->set_value_bias(diagnostics.value_bias);
  summary->set_value_abs_error(diagnostics.value_abs_error);
  summary->set_policy_entropy(diagnostics.policy_entropy);
  summary->set_sigma(result.normalization.sigma);
  summary->set_nu(result.normalization.nu);
  summary->set_exploration_c(result.exploration_c);
  const OperationCounts after = player_->counts();
  if (after.traces > before.traces) {
    summary->set_mean_depth(
        static_cast<double>(after.path_steps - before.path_steps) /
        static_cast<double>(after.traces - before.traces));
  }
  ToProto(next, builder.mutable_resume_point());
  const int part_samples =
      options_.max_part_samples > 0
          ? std::min(options_.max_part_samples, shape_.max_part_samples)
          : shape_.max_part_samples;
  std::vector<proto::Envelope> parts =
      builder.FinishInParts(after, part_samples);
  next_sequence_ += parts.size();
  return parts;
}

absl::Status ActorSession::PlayEpisodes() {
  const bool sync = link_->welcome().schedule() == proto::SCHEDULE_SYNC;
  while (!Stopping()) {
    PONDER_RETURN_IF_ERROR(ApplyNewestWeights());
    // Sync: play on once the learner has acknowledged our last episode and
    // we hold the weights it trained on it. Any schedule: at most
    // max_unacked_batches in flight.
    while (!Stopping() &&
           ((sync && (link_->unacked_batches() > 0 ||
                      *held_version_ < link_->required_version())) ||
            link_->unacked_batches() >= options_.max_unacked_batches)) {
      PONDER_RETURN_IF_ERROR(link_->Pump(0.05));
      PONDER_RETURN_IF_ERROR(ApplyNewestWeights());
    }
    // A modeled budget checked only between episodes stops here.
    if (Stopping() || ModeledSpent()) break;
    ledger_.Switch(TimeCategory::kOther);
    poll_seconds_ = 0.0;
    const OperationCounts before = player_->counts();
    absl::StatusOr<EpisodeResult> result =
        player_->Play([this] { return ShouldStop(); });
    PONDER_RETURN_IF_ERROR(play_error_);
    PONDER_RETURN_IF_ERROR(result.status());
    // The search's interval splits into plan, act and its messaging.
    CategorySeconds known;
    known[TimeCategory::kMessaging] = poll_seconds_;
    for (const StepRecord& step : result->steps) {
      known[TimeCategory::kPlan] += step.plan_seconds;
      known[TimeCategory::kAct] += step.act_seconds;
    }
    ledger_.ChargeSplit(known);
    // Diagnosed on the search's own targets, before any replacement.
    const EpisodeDiagnostics diagnostics = DiagnoseEpisode(result->steps);
    if (config_.value_target == ValueTarget::kReturn && result->finished) {
      UseReturnsAsValueTargets(&result->steps);
    }
    if (const int clamped = ClampValueTargets(shape_.value, &result->steps)) {
      clamp_log_.Record(
          absl::StrCat("actor ", name_),
          absl::StrCat("clamped ", clamped, " of ", result->steps.size(),
                       " value targets into [", shape_.value.low, ", ",
                       shape_.value.high,
                       "]: the search's values drifted that far past the "
                       "returns (the learner would refuse the episode)"));
    }
    for (const proto::Envelope& part :
         EncodeEpisode(*result, diagnostics, before)) {
      PONDER_RETURN_IF_ERROR(link_->SendBatch(part, ModeledSeconds()));
    }
    if (!result->finished) break;
  }
  return absl::OkStatus();
}

void ActorSession::Finish() {
  const std::string why =
      link_->stopped()
          ? absl::StrCat("the learner's stop (", link_->stop_reason(), ")")
      : interrupted_()             ? "a signal"
      : link_->deadline().Passed() ? "the deadline"
      : ModeledSpent()             ? "the modeled budget"
                                   : "an error";
  const bool departing =
      !link_->stopped() && !link_->deadline().Passed() && !ModeledSpent();
  absl::Status status = link_->SendLedger(player_->counts(), /*final=*/true,
                                          /*in_search=*/false, departing);
  // Give the last batch and report time to leave.
  socket_->SetLinger(2.0);
  Log(absl::StrCat("actor ", name_),
      absl::StrCat(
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
