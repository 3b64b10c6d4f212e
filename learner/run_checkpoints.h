// A learner session's checkpoints and resume points, and what a resumed run
// carries over from its earlier learner processes: the intermediate
// checkpoints on the budget clock (each with a resume point,
// learner/resume_point.h), the final checkpoint, and the time, connections
// and checkpoint failures counted before the resume.
//
//   RunCheckpoints checkpoints(config, parts, state, ...);
//   checkpoints.Restore(state);  // a resumed run, before the budget starts
//   checkpoints.StartBudget();
//   checkpoints.OnBudgetStarted();
//   PONDER_RETURN_IF_ERROR(checkpoints.MaybeCheckpoint());  // each turn
//
// A checkpoint that fails is counted and retried, ever less often (up to
// once a checkpoint interval) and logged at most once per interval of wall
// time after the first few; it never ends a run that can still finish. A
// resume point is written only once every row recorded before it is on
// disk, so resuming from it never finds rows missing. Rows that cannot be
// written (a full disk) wait in the RunWriter; once they have waited for a
// whole checkpoint interval of the budget, StopReason() says the run must
// stop: it then resumes from its last resume point once there is room.
#ifndef PONDER_LEARNER_RUN_CHECKPOINTS_H_
#define PONDER_LEARNER_RUN_CHECKPOINTS_H_

#include <cstdint>
#include <optional>
#include <string>

#include "absl/status/status.h"
#include "budget/budget_meter.h"
#include "budget/time_ledger.h"
#include "common/rate_limited_log.h"
#include "learner/actor_roster.h"
#include "learner/learner_parts.h"
#include "learner/learner_training.h"
#include "learner/run_statistics.h"
#include "proto/ponder.pb.h"
#include "proto/resume_point.pb.h"
#include "settings/experiment_config.h"

namespace ponder {

class RunCheckpoints {
 public:
  // All must outlive it; `state` is the run's, as it changes. `ledger` is
  // this learner process's own.
  RunCheckpoints(const ExperimentConfig& config, const LearnerParts& parts,
                 const proto::RunState& state, TimeLedger* ledger,
                 BudgetMeter* budget, const ActorRoster& roster,
                 const RunStatistics& stats, LearnerTraining* training);

  // A resumed run: what its earlier learner processes spent and where its
  // checkpoints stand. The roster, statistics and weights version are
  // restored (by their owners) before.
  void Restore(const proto::SessionState& state);
  bool resumed() const { return resumed_.has_value(); }

  // Starts the budget with what the run's earlier processes spent (nothing,
  // for a new run).
  void StartBudget();
  // The budget has started: a resumed run charges the slots' earlier
  // processes and the learner's training; a new one schedules its first
  // checkpoint.
  void OnBudgetStarted();
  // While running: the checkpoint that is due, if any.
  absl::Status MaybeCheckpoint();
  // While running: why the run must stop now, if its records have waited
  // to be written for a whole checkpoint interval of the budget.
  std::optional<std::string> StopReason();
  // The final checkpoint, and with `resume_point` also a resume point (a
  // stopped run resumes from there); returns the checkpoint's status.
  absl::Status WriteFinal(bool resume_point);

  // The learner's own ledger, earlier processes' included.
  LedgerTotals LearnerLedger() const;
  // Connections refused at the CURVE handshake, earlier processes' included.
  int64_t RefusedConnections() const;
  int64_t checkpoint_failures() const { return checkpoint_failures_; }

 private:
  absl::Status WriteCheckpoint(int64_t seconds);
  // The training state and the session's, for `ponder learner --resume`.
  absl::Status WriteResumePoint();
  bool running() const { return state_ == proto::RUN_STATE_RUNNING; }

  const ExperimentConfig& config_;
  const LearnerParts& parts_;
  const proto::RunState& state_;
  TimeLedger* ledger_;
  BudgetMeter* budget_;
  const ActorRoster& roster_;
  const RunStatistics& stats_;
  LearnerTraining* training_;
  double next_checkpoint_ = 0.0;
  int64_t checkpoint_failures_ = 0;
  int failures_in_a_row_ = 0;  // of intermediate checkpoints
  RateLimitedLog failure_log_;
  // Budget used when rows first waited to be written, while they wait.
  std::optional<double> unwritten_since_;
  int64_t refused_before_resume_ = 0;  // by the learners before a resume
  int64_t resume_points_ = 0;
  // A resumed run: what its earlier learner processes spent.
  std::optional<proto::SessionState> resumed_;
  LedgerTotals learner_carried_;
};

}  // namespace ponder

#endif  // PONDER_LEARNER_RUN_CHECKPOINTS_H_
