#include "actor/actor_session.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "actor/player_resume_wire.h"
#include "common/log.h"
#include "common/status_macros.h"
#include "transport/convert.h"
#include "transport/sample_batch.h"
#include "transport/validation.h"

namespace ponder {

ActorSession::ActorSession(const ExperimentConfig& config,
                           const ActorOptions& options, const ActorParts& parts,
                           absl::FunctionRef<bool()> interrupted)
    : config_(config),
      options_(options),
      parts_(parts),
      interrupted_(interrupted),
      ledger_(parts_.clock),
      clamp_log_(parts_.clock),
      name_(options.name) {}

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
  // The learner's weights replace these before the first episode.
  PONDER_ASSIGN_OR_RETURN(PolicyValueNetwork network,
                          PolicyValueNetwork::Create(parts_.shape.network, 0));
  network_.emplace(std::move(network));
  LearnerLinkOptions link;
  link.connect = options_.connect;
  link.connect_timeout_s = options_.connect_timeout_s;
  link.learner_timeout_s = options_.learner_timeout_s;
  link_ = std::make_unique<LearnerLink>(link, config_, parts_.shape,
                                        parts_.socket, parts_.clock, &ledger_);
  return absl::OkStatus();
}

absl::Status ActorSession::MakePlayer() {
  name_ = absl::StrCat("actor-", link_->welcome().actor_index());
  PONDER_ASSIGN_OR_RETURN(
      player_,
      parts_.players->Make(
          static_cast<uint64_t>(link_->welcome().actor_index()), &*network_));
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
  const double now = parts_.clock->WallSeconds();
  if (now < next_poll_) return false;
  next_poll_ = now + options_.poll_every_s;
  absl::Status status = link_->Pump(0.0, /*in_search=*/true);
  if (status.ok() && now >= next_report_) {
    next_report_ =
        now + (link_->budget().ChargesLedgers() ? options_.report_every_cpu_s
                                                : options_.report_every_wall_s);
    status = link_->SendLedger(player_->counts(), /*final=*/false,
                               /*in_search=*/true);
  }
  poll_seconds_ += parts_.clock->WallSeconds() - now;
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
          ? std::min(options_.max_part_samples, parts_.shape.max_part_samples)
          : parts_.shape.max_part_samples;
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
    // A share checked only between episodes stops here.
    if (Stopping() || ShareSpent()) break;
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
    if (const int clamped =
            ClampValueTargets(parts_.shape.value, &result->steps)) {
      clamp_log_.Record(
          absl::StrCat("actor ", name_),
          absl::StrCat("clamped ", clamped, " of ", result->steps.size(),
                       " value targets into [", parts_.shape.value.low, ", ",
                       parts_.shape.value.high,
                       "]: the search's values drifted that far past the "
                       "returns (the learner would refuse the episode)"));
    }
    for (const proto::Envelope& part :
         EncodeEpisode(*result, diagnostics, before)) {
      // What the learner would refuse is not sent: weights it sent, huge
      // but finite, can make the network's outputs overflow.
      if (absl::Status sendable =
              ValidateEnvelope(part, parts_.shape, Receiver::kLearner);
          !sendable.ok()) {
        return absl::FailedPreconditionError(absl::StrCat(
            "episode ", part.sample_batch().episode(),
            " is not sent: the learner would refuse it (", sendable.message(),
            "); the network with weights version ", *held_version_,
            " gives numbers out of range"));
      }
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
      : interrupted_() ? "a signal"
      : ShareSpent()   ? link_->budget().share_end()
                       : "an error";
  const bool departing = !link_->stopped() && !ShareSpent();
  absl::Status status = link_->SendLedger(player_->counts(), /*final=*/true,
                                          /*in_search=*/false, departing);
  // Give the last batch and report time to leave.
  parts_.socket->SetLinger(2.0);
  Log(absl::StrCat("actor ", name_),
      absl::StrCat(
          "stopping on ", why,
          status.ok() ? "" : absl::StrCat(" (", status.message(), ")")));
}

}  // namespace ponder
