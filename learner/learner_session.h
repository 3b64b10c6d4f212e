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
#ifndef PONDER_LEARNER_LEARNER_SESSION_H_
#define PONDER_LEARNER_LEARNER_SESSION_H_

#include <optional>
#include <string>
#include <vector>

#include "absl/functional/function_ref.h"
#include "absl/status/status.h"
#include "common/clock.h"
#include "common/global_budget.h"
#include "common/rate_limited_log.h"
#include "common/time_ledger.h"
#include "costs/cost_profile.h"
#include "learner/actor_roster.h"
#include "learner/episode_assembler.h"
#include "learner/run_statistics.h"
#include "learner/training_schedule.h"
#include "proto/ponder.pb.h"
#include "proto/resume_point.pb.h"
#include "rundir/run_writer.h"
#include "settings/experiment_config.h"
#include "transport/socket.h"
#include "transport/wire_shape.h"

namespace ponder {

struct LearnerOptions {
  std::string bind;     // required, e.g. "tcp://127.0.0.1:5555"
  std::string out_dir;  // required: the run directory
  // Continue the run in out_dir from its resume point if it holds one
  // (else start it); without, a directory holding a run is refused.
  bool resume = false;
  // CURVE keys for the socket bound at `bind`, or none.
  SocketSecurity security;
  double progress_every_s = 0.5;
  // After Stop, how long actors get to send their final ledgers.
  double stop_grace_s = 3.0;
  // Largest number of async updates between two looks at the inbox.
  int updates_per_poll = 8;
  // Silence after which an actor counts as departed (its slot then goes to
  // the next newcomer). Live actors report at least every second.
  double actor_timeout_s = 10.0;
};

// What a session works with; the pointers must outlive it.
struct LearnerParts {
  Clock* clock = nullptr;
  Socket* socket = nullptr;  // a bound ROUTER
  RunWriter* writer = nullptr;
  TrainingSchedule* training = nullptr;
  WireShape shape;
  // Modeled budgets: the profile's name and its rates for this run.
  std::optional<std::string> cost_profile;
  ChargeRates rates;
  // Whether the socket admits only authenticated peers (CURVE): then any
  // peer's Ping learns the run's state, not only an admitted actor's.
  bool peers_authenticated = false;
};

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
  uint64_t weights_version() const { return weights_version_; }
  double overshoot_s() const;
  // This learner process's run identity (proto/ponder.proto).
  uint64_t run_id() const { return run_id_; }

 private:
  absl::Status Handle(const RawMessage& raw);
  // The checks that need the conversation so far; `actor` is the sender's
  // slot, null for a peer that has not been admitted.
  absl::Status CheckInContext(const proto::Envelope& envelope,
                              const ActorEntry* actor) const;
  absl::Status OnHello(const std::string& peer, const proto::Hello& hello);
  // One SampleBatch part, acknowledged; OnEpisode once an episode is whole.
  absl::Status OnSamples(const std::string& peer, ActorEntry* actor,
                         const proto::SampleBatch& part);
  absl::Status OnEpisode(ActorEntry* actor, const proto::SampleBatch& batch);
  void OnLedgerReport(ActorEntry* actor, const proto::LedgerReport& report);
  // Answers a Hello of another protocol version with a Refusal, so that the
  // actor learns why instead of timing out.
  absl::Status RefuseOtherProtocol(const RawMessage& raw);
  absl::Status SendTo(const std::string& peer, const proto::Envelope& envelope);
  absl::Status SendWeights(const std::string& peer, ActorEntry* actor);
  absl::Status Publish();
  absl::Status TrainAsync();
  absl::Status TrainOnEpisode();
  void ChargeTraining();
  void BeginFinishing(const std::string& reason);
  // Marks the actors whose connection dropped or that fell silent.
  void DepartLostActors();
  // At the end of the stop grace: the actors whose connection dropped while
  // the run finished and that never sent their final report departed.
  void DepartDroppedUnreported();
  absl::Status MaybeStartBudget();
  absl::Status MaybeCheckpoint();
  absl::Status WriteCheckpoint(int64_t seconds);
  // The training state and the session's, for `ponder learner --resume`.
  absl::Status WriteResumePoint();
  // The learner's own ledger, earlier processes' included.
  LedgerTotals LearnerLedger() const;
  // Connections refused at the CURVE handshake, earlier processes' included.
  int64_t RefusedConnections();
  absl::Status WriteProgress(proto::RunState state);
  proto::Envelope Start() const;
  proto::Envelope Pong(uint64_t nonce, bool reveal_state) const;
  bool modeled() const { return config_.budget_kind == BudgetKind::kModeled; }
  bool running() const { return state_ == proto::RUN_STATE_RUNNING; }

  const ExperimentConfig& config_;
  const LearnerOptions& options_;
  LearnerParts parts_;
  absl::FunctionRef<bool()> interrupted_;
  TimeLedger ledger_;
  GlobalBudget budget_;
  ActorRoster roster_;
  RunStatistics stats_;
  EpisodeAssembler assembler_{parts_.shape};
  RateLimitedLog bad_message_log_{parts_.clock};
  RateLimitedLog refusal_log_{parts_.clock};

  const uint64_t run_id_;
  const double began_s_;  // learner wall clock at construction
  proto::RunState state_ = proto::RUN_STATE_WAITING_FOR_ACTORS;
  uint64_t weights_version_ = 0;
  proto::Envelope weights_message_;  // the newest weights, encoded once
  double next_checkpoint_ = 0.0;
  double next_progress_ = 0.0;
  double finishing_since_ = 0.0;
  // Peers whose connection dropped while the run finished (a final report
  // may still be queued behind the drop).
  std::vector<std::string> dropped_while_finishing_;
  // Budget used when finishing began, and at the newest final report: the
  // run ends at the later of the two, never at a wait for a dead actor.
  double used_at_finishing_ = 0.0;
  double used_at_last_final_ = 0.0;
  double final_used_ = 0.0;
  int64_t checkpoint_failures_ = 0;
  int64_t refused_before_resume_ = 0;  // by the learners before a resume
  int64_t resume_points_ = 0;
  // A resumed run: what its earlier learner processes spent.
  std::optional<proto::SessionState> resumed_;
  LedgerTotals learner_carried_;
  bool interrupted_run_ = false;
};

}  // namespace ponder

#endif  // PONDER_LEARNER_LEARNER_SESSION_H_
