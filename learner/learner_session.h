// The learner's conversation with its actors and the budget loop around it
// (the protocol is described once, in proto/ponder.proto): it admits actors,
// hands them weights, starts the budget once config.actors hold weights,
// takes their batches into training, stops them at the deadline and writes
// the run directory as it goes.
//
//   LearnerSession session(config, options, parts, interrupted);
//   PONDER_RETURN_IF_ERROR(session.Begin());
//   while (!session.done()) PONDER_RETURN_IF_ERROR(session.Step());
//   PONDER_RETURN_IF_ERROR(session.Finish());
//
// Everything it touches is passed in (LearnerParts), so a test drives it
// message by message over an inproc:// socket with a SimulatedClock.
// Bad messages are logged, counted and dropped; so are messages that are
// well formed but cannot be true (another run's, a ledger claiming more time
// than has passed, counts that go backwards or disagree with the samples).
//
// The session owns the run's state, budget, ledger, roster and statistics,
// and routes each message and each turn to the part whose job it is:
// ActorAdmission (who joins; the quorum), SampleIntake (samples, ledger
// reports and their checks), LearnerTraining (training and publishing
// weights), RunCheckpoints (checkpoints and resuming) and RunFinishing (the
// end of the run and its records).
#ifndef PONDER_LEARNER_LEARNER_SESSION_H_
#define PONDER_LEARNER_LEARNER_SESSION_H_

#include <cstdint>
#include <string>

#include "absl/functional/function_ref.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "settings/experiment_config.h"
#include "budget/budget_meter.h"
#include "budget/time_ledger.h"
#include "learner/actor_admission.h"
#include "learner/actor_outbox.h"
#include "learner/actor_roster.h"
#include "learner/learner_parts.h"
#include "learner/learner_training.h"
#include "learner/run_checkpoints.h"
#include "learner/run_finishing.h"
#include "learner/run_statistics.h"
#include "learner/sample_intake.h"
#include "proto/ponder.pb.h"
#include "proto/resume_point.pb.h"
#include "transport/socket.h"

namespace ponder {

class LearnerSession {
 public:
  LearnerSession(const ExperimentConfig& config, const LearnerOptions& options,
                 const LearnerParts& parts,
                 absl::FunctionRef<bool()> interrupted);

  // A resumed run: continues from `state` (learner/resume_point.h), whose
  // training state parts.training already holds. Before Begin().
  absl::Status Restore(const proto::SessionState& state);
  // Writes the first progress.json.
  absl::Status Begin();
  // One turn: the inbox (briefly waiting when idle), the budget, async
  // training, checkpoints and progress.
  absl::Status Step();
  bool done() const { return state_ == proto::RUN_STATE_DONE; }
  // The final checkpoint, budget.json, summary.json and progress.json.
  absl::Status Finish();
  // Marks the run failed in progress.json.
  void Fail();

  proto::RunState state() const { return state_; }
  const RunStatistics& statistics() const { return stats_; }
  uint64_t weights_version() const { return training_.weights_version(); }
  double overshoot_s() const { return finishing_.overshoot_s(); }
  // This learner process's run identity (proto/ponder.proto).
  uint64_t run_id() const { return run_id_; }

 private:
  // Up to a turn's messages; whether the inbox was drained.
  absl::StatusOr<bool> HandleInbox();
  absl::Status Handle(const RawMessage& raw);
  void BeginFinishing(const std::string& reason);
  absl::Status MaybeStartBudget();
  bool running() const { return state_ == proto::RUN_STATE_RUNNING; }

  const ExperimentConfig& config_;
  LearnerParts parts_;
  absl::FunctionRef<bool()> interrupted_;
  const uint64_t run_id_;
  proto::RunState state_ = proto::RUN_STATE_WAITING_FOR_ACTORS;
  TimeLedger ledger_;  // the learner process's own
  std::unique_ptr<BudgetMeter> budget_;
  ActorRoster roster_;
  RunStatistics stats_;  // counted by intake_, read by the others
  ActorOutbox outbox_;
  LearnerTraining training_;
  RunCheckpoints checkpoints_;
  ActorAdmission admission_;
  SampleIntake intake_;
  RunFinishing finishing_;
};

}  // namespace ponder

#endif  // PONDER_LEARNER_LEARNER_SESSION_H_
