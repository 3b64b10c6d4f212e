#include "learner/sample_intake.h"

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "learner/claim_checks.h"
#include "learner/learner_messages.h"
#include "rundir/records.h"
#include "transport/convert.h"

namespace ponder {
namespace {

// What a ledger report may claim beyond the wall time that has passed: the
// actor's clock and ours differ a little, and its report travels.
constexpr double kLedgerSlack_s = 2.0;
// An actor plays on one thread: its CPU seconds are at most its wall
// seconds and a tenth for ZeroMQ's I/O thread, whatever the learner's host
// has, so that one report cannot charge a CPU budget more than one busy
// actor does.
constexpr double kActorCores = 1.1;

}  // namespace

SampleIntake::SampleIntake(const ExperimentConfig& config,
                           const LearnerParts& parts,
                           const proto::RunState& state, uint64_t run_id,
                           BudgetMeter* budget, RunStatistics* stats,
                           LearnerTraining* training, ActorOutbox* outbox)
    : config_(config),
      parts_(parts),
      state_(state),
      run_id_(run_id),
      budget_(budget),
      stats_(stats),
      training_(training),
      outbox_(outbox),
      assembler_(parts.shape),
      bad_message_log_(parts.clock),
      began_s_(parts.clock->WallSeconds()) {}

void SampleIntake::DropBadMessage(const absl::Status& why) {
  stats_->AddBadMessage();
  bad_message_log_.Record(
      kLearnerLog,
      absl::StrCat("dropped a bad message (", stats_->bad_messages(),
                   " so far): ", why.message()));
}

absl::Status SampleIntake::OnSamples(const std::string& peer, ActorEntry* actor,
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
      DropBadMessage(episode.status());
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
  return outbox_->SendTo(
      peer, SampleAckMessage(part.sequence(), training_->weights_version(),
                             budget_->Remaining()));
}

absl::Status SampleIntake::OnEpisode(ActorEntry* actor,
                                     const proto::SampleBatch& batch) {
  const int64_t dropped =
      parts_.training->AddEpisode(batch, training_->weights_version());
  stats_->AddBatch(batch, dropped);
  const proto::EpisodeResult& result = batch.result();
  if (result.finished() && state_ != proto::RUN_STATE_WAITING_FOR_ACTORS) {
    EpisodeRow row;
    row.time_s = budget_->Used();
    row.actor = actor->name;
    row.episode = batch.episode();
    row.weights_version = batch.weights_version();
    row.result = result;
    row.replay_terminated_share = parts_.training->replay_terminated_share();
    stats_->AddEpisode(row.time_s, result.total_return());
    parts_.writer->AppendEpisode(row);
  } else {
    stats_->AddUnfinishedEpisode();
  }
  if (parts_.training->sync() && result.finished() && running() &&
      !budget_->Exhausted()) {
    return training_->TrainOnEpisode();
  }
  return absl::OkStatus();
}

void SampleIntake::OnLedgerReport(ActorEntry* actor,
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
}

absl::Status SampleIntake::CheckInContext(const proto::Envelope& envelope,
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
    if (wall > passed + kLedgerSlack_s ||
        cpu > kActorCores * (passed + kLedgerSlack_s)) {
      return absl::InvalidArgumentError(absl::StrCat(
          "a ledger claiming ", wall, " s wall and ", cpu, " s CPU when ",
          passed, " s have passed since the learner began"));
    }
    return CheckReportClaims(*actor, FromProto(report.counts()), config_,
                             parts_.shape.max_episode_steps);
  }
  return absl::OkStatus();
}

}  // namespace ponder
