#include "learner/run_checkpoints.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/log.h"
#include "common/status_macros.h"
#include "learner/resume_point.h"
#include "transport/convert.h"

namespace ponder {
namespace {

// After the first few, failures are logged at most this often (wall time).
constexpr double kFailureLogIntervalS = 30.0;

}  // namespace

RunCheckpoints::RunCheckpoints(const ExperimentConfig& config,
                               const LearnerParts& parts,
                               const proto::RunState& state, TimeLedger* ledger,
                               BudgetMeter* budget, const ActorRoster& roster,
                               const RunStatistics& stats,
                               LearnerTraining* training)
    : config_(config),
      parts_(parts),
      state_(state),
      ledger_(ledger),
      budget_(budget),
      roster_(roster),
      stats_(stats),
      training_(training),
      failure_log_(parts.clock,
                   {.burst = 3, .interval_s = kFailureLogIntervalS}) {}

void RunCheckpoints::Restore(const proto::SessionState& state) {
  learner_carried_.wall = FromProto(state.learner_wall());
  learner_carried_.cpu = FromProto(state.learner_cpu());
  next_checkpoint_ = state.next_checkpoint_s();
  checkpoint_failures_ = state.checkpoint_failures();
  refused_before_resume_ = state.refused_connections();
  resume_points_ = state.number();
  resumed_ = state;
  Log(kLearnerLog, absl::StrCat("resuming at ", state.budget_used_s(),
                                " s into the budget: weights version ",
                                training_->weights_version(), ", ",
                                stats_.episodes(), " episodes so far"));
}

int64_t RunCheckpoints::RefusedConnections() const {
  return refused_before_resume_ + parts_.socket->refused_connections();
}

LedgerTotals RunCheckpoints::LearnerLedger() const {
  LedgerTotals total = learner_carried_;
  const LedgerTotals own = ledger_->Totals();
  total.wall += own.wall;
  total.cpu += own.cpu;
  return total;
}

void RunCheckpoints::StartBudget() {
  budget_->Start(resumed_.has_value() ? resumed_->budget_used_s() : 0.0,
                 learner_carried_);
}

void RunCheckpoints::OnBudgetStarted() {
  if (resumed_.has_value()) {
    // The slots' earlier processes stay charged.
    for (const ActorEntry& slot : roster_.slots()) {
      budget_->ChargePeerLedger(slot.index, slot.TotalLedger());
      budget_->ChargePeerCounts(slot.index, slot.TotalCounts());
    }
    training_->ChargeTraining();
  } else {
    next_checkpoint_ = config_.ResolvedCheckpointEvery();
  }
}

absl::Status RunCheckpoints::MaybeCheckpoint() {
  if (!running() || budget_->Used() < next_checkpoint_) {
    return absl::OkStatus();
  }
  const int64_t seconds = std::llround(next_checkpoint_);
  const double every = config_.ResolvedCheckpointEvery();
  next_checkpoint_ += every;
  if (seconds <= 0) return absl::OkStatus();
  LedgerScope scope(ledger_, TimeCategory::kOther);
  absl::Status status = WriteCheckpoint(seconds);
  if (status.ok()) {
    failures_in_a_row_ = 0;
    return absl::OkStatus();
  }
  // A full disk or a flaky volume must not end a run that can still
  // finish: the final checkpoint and reports may yet be written. Tried
  // again after a tenth of the interval, then after twice as long each
  // time, up to the interval.
  ++checkpoint_failures_;
  ++failures_in_a_row_;
  const int doublings = std::min(failures_in_a_row_ - 1, 4);
  const double retry_after =
      std::min(every, every / 10.0 * std::ldexp(1.0, doublings));
  next_checkpoint_ = budget_->Used() + retry_after;
  failure_log_.Record(
      kLearnerLog,
      absl::StrCat("the checkpoint at ", seconds, " s failed (trying again at ",
                   std::llround(next_checkpoint_), " s): ", status.message()));
  return absl::OkStatus();
}

std::optional<std::string> RunCheckpoints::StopReason() {
  // The next append may have written the rows that waited, before this.
  const absl::Status flushed = parts_.writer->unwritten_rows() == 0
                                   ? absl::OkStatus()
                                   : parts_.writer->Flush();
  if (flushed.ok()) {
    if (unwritten_since_.has_value()) {
      Log(kLearnerLog, "the records that waited are written");
    }
    unwritten_since_.reset();
    return std::nullopt;
  }
  const double every = config_.ResolvedCheckpointEvery();
  if (!unwritten_since_.has_value()) {
    unwritten_since_ = budget_->Used();
    Log(kLearnerLog,
        absl::StrCat(flushed.message(),
                     "; the rows are kept and written once there is room; "
                     "the run stops if they still wait after ",
                     every, " s of the budget"));
  }
  if (budget_->Used() - *unwritten_since_ < every) return std::nullopt;
  return absl::StrCat("its records could not be written for ", every,
                      " s of the budget (", flushed.message(), ")");
}

absl::Status RunCheckpoints::WriteFinal(bool resume_point) {
  const absl::Status checkpoint = parts_.training->SaveCheckpoint(
      parts_.writer->directory().final_checkpoint());
  if (!checkpoint.ok()) {
    ++checkpoint_failures_;
    Log(kLearnerLog,
        absl::StrCat("the final checkpoint failed: ", checkpoint.message()));
  }
  if (resume_point) {
    absl::Status resume = WriteResumePoint();
    if (!resume.ok()) {
      ++checkpoint_failures_;
      Log(kLearnerLog,
          absl::StrCat("the resume point failed: ", resume.message()));
    }
  }
  return checkpoint;
}

absl::Status RunCheckpoints::WriteCheckpoint(int64_t seconds) {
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

absl::Status RunCheckpoints::WriteResumePoint() {
  const RunDirectory& directory = parts_.writer->directory();
  // The rows it counts must be on disk, or resuming would find them missing.
  PONDER_RETURN_IF_ERROR(parts_.writer->Flush());
  const int64_t number = resume_points_ + 1;
  PONDER_RETURN_IF_ERROR(
      parts_.training->SaveState(directory.ResumeTraining(number)));
  proto::SessionState state;
  state.set_number(number);
  state.set_weights_version(training_->weights_version());
  state.set_budget_used_s(budget_->Used());
  const LedgerTotals learner = LearnerLedger();
  ToProto(learner.wall, state.mutable_learner_wall());
  ToProto(learner.cpu, state.mutable_learner_cpu());
  roster_.SaveTo(state.mutable_slots());
  *state.mutable_statistics() = stats_.State();
  SetMark(parts_.writer->Mark(), &state);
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

}  // namespace ponder
