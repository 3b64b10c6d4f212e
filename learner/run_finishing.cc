#include "learner/run_finishing.h"

#include <algorithm>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/log.h"
#include "common/status_macros.h"
#include "learner/learner_messages.h"
#include "learner/run_report.h"
#include "metrics/run_metrics.h"
#include "rundir/records.h"

namespace ponder {
RunFinishing::RunFinishing(const ExperimentConfig& config,
                           const LearnerOptions& options,
                           const LearnerParts& parts,
                           const proto::RunState& state, TimeLedger* ledger,
                           const BudgetMeter& budget, ActorRoster* roster,
                           const RunStatistics& stats,
                           const LearnerTraining& training,
                           RunCheckpoints* checkpoints, ActorOutbox* outbox)
    : config_(config),
      options_(options),
      parts_(parts),
      state_(state),
      ledger_(ledger),
      budget_(budget),
      roster_(roster),
      stats_(stats),
      training_(training),
      checkpoints_(checkpoints),
      outbox_(outbox),
      progress_failures_(parts.clock, {.burst = 1, .interval_s = 30.0}) {}

void RunFinishing::Begin(const std::string& reason) {
  Log(kLearnerLog, absl::StrCat("stopping: ", reason));
  reason_ = reason;
  finishing_since_ = parts_.clock->WallSeconds();
  used_at_finishing_ = budget_.Used();
  const proto::Envelope stop = StopMessage(reason);
  for (const ActorEntry& slot : roster_->slots()) {
    if (!slot.final_report && !slot.departed) {
      outbox_->SendTo(slot.peer, stop).IgnoreError();
    }
  }
}

void RunFinishing::DepartLostActors() {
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
    ActorEntry* actor = roster_->Find(peer);
    if (actor != nullptr && roster_->Depart(actor)) {
      Log(kLearnerLog, absl::StrCat(actor->name,
                                    "'s connection dropped: it departed; "
                                    "its slot awaits a replacement"));
    }
  }
  for (const ActorEntry* actor : roster_->DepartSilent(
           parts_.clock->WallSeconds(), options_.actor_timeout_s)) {
    Log(kLearnerLog,
        absl::StrCat(actor->name, " has been silent for ",
                     options_.actor_timeout_s,
                     " s: it departed; its slot awaits a replacement"));
  }
}

void RunFinishing::DepartDroppedUnreported() {
  for (const std::string& peer : dropped_while_finishing_) {
    ActorEntry* actor = roster_->Find(peer);
    if (actor != nullptr && roster_->Depart(actor)) {
      Log(kLearnerLog,
          absl::StrCat(actor->name,
                       "'s connection dropped while the run finished "
                       "and it never sent its final report: it "
                       "departed"));
    }
  }
}

void RunFinishing::OnLedgerReport(ActorEntry* actor,
                                  const proto::LedgerReport& report) {
  if (!report.final() || actor->final_report) return;
  used_at_last_final_ = budget_.Used();
  const bool run_goes_on =
      report.departing() && state_ != proto::RUN_STATE_FINISHING;
  roster_->FinalReport(actor, run_goes_on);
  Log(kLearnerLog, absl::StrCat(actor->name, " has stopped",
                                run_goes_on ? " before the run's end: its slot "
                                              "awaits a replacement"
                                            : ""));
}

bool RunFinishing::Over(double now) {
  const bool all_final = roster_->AllFinal();
  if (!all_final && now - finishing_since_ <= options_.stop_grace_s) {
    return false;
  }
  if (!all_final) {
    Log(kLearnerLog, "some actors did not report before the grace");
    DepartDroppedUnreported();
  }
  final_used_ = std::max(used_at_finishing_, used_at_last_final_);
  return true;
}

double RunFinishing::overshoot_s() const {
  return std::max(0.0, final_used_ - config_.budget_seconds);
}

void RunFinishing::WriteProgressIfDue(double now) {
  if (now < next_progress_) return;
  next_progress_ = now + options_.progress_every_s;
  LedgerScope scope(ledger_, TimeCategory::kOther);
  const absl::Status written = WriteProgress(state_);
  if (!written.ok()) {
    progress_failures_.Record(
        kLearnerLog,
        absl::StrCat("progress.json is not up to date: ", written.message()));
  }
}

absl::Status RunFinishing::WriteProgress(proto::RunState state) {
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
  progress.weights_version = training_.weights_version();
  progress.actors_joined = roster_->size();
  progress.actors_expected = config_.actors;
  progress.state = state;
  PONDER_RETURN_IF_ERROR(parts_.writer->WriteProgress(progress));
  const BudgetReport so_far = MakeBudgetReport(ReportInputs(budget_.Used()));
  PONDER_RETURN_IF_ERROR(parts_.writer->WriteBudgetSoFar(so_far));
  if (parts_.metrics != nullptr) PublishMetrics(progress, so_far);
  return absl::OkStatus();
}

RunReportInputs RunFinishing::ReportInputs(double elapsed_s) const {
  return {.config = config_,
          .parts = parts_,
          .budget = budget_,
          .ledger = checkpoints_->LearnerLedger(),
          .roster = *roster_,
          .stats = stats_,
          .weights_version = training_.weights_version(),
          .elapsed_s = elapsed_s,
          .checkpoint_failures = checkpoints_->checkpoint_failures(),
          .refused_connections = checkpoints_->RefusedConnections()};
}

void RunFinishing::PublishMetrics(const RunProgress& progress,
                                  const BudgetReport& budget) const {
  const RunSummary counts = MakeRunSummary(ReportInputs(budget_.Used()));
  MetricFamilies metrics;
  AddRunMetrics({.progress = &progress,
                 .summary = &counts,
                 .budget = &budget,
                 .refused_hellos = roster_->refused_hellos()},
                {}, &metrics);
  parts_.metrics->Publish(metrics);
}

absl::Status RunFinishing::Finish() {
  // The reports are written even when the checkpoint cannot be: they hold
  // the run's result. A stopped run (SIGTERM: a preempted pod, Ctrl-C)
  // resumes from its resume point.
  const bool finished = !stopped_ && budget_.started();
  const absl::Status checkpoint = checkpoints_->WriteFinal(
      /*resume_point=*/stopped_ && budget_.started());
  const RunReportInputs inputs = ReportInputs(final_used_);
  RunSummary summary = MakeRunSummary(inputs);
  summary.finished = finished;
  absl::Status reports = parts_.writer->WriteBudget(MakeBudgetReport(inputs));
  if (reports.ok()) reports = parts_.writer->WriteSummary(summary);
  if (reports.ok()) reports = WriteProgress(proto::RUN_STATE_DONE);
  if (!reports.ok()) {
    return absl::UnavailableError(absl::StrCat(
        "the run's reports could not be written (", reports.message(),
        "); it was ending: ", reason_,
        ". It resumes from its last resume point with --resume once there "
        "is room"));
  }
  if (finished && !checkpoint.ok()) {
    Log(kLearnerLog,
        "the run finished, but without its final checkpoint (checkpoint.bin); "
        "--resume runs its last part again to write one");
  }
  return absl::OkStatus();
}

}  // namespace ponder
