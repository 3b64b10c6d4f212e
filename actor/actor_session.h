// An actor's play under its learner's budget: it plays episodes with the
// search and ships their samples to the learner through a LearnerLink
// (actor/learner_link.h; the conversation is described in
// proto/ponder.proto).
//
//   ActorSession session(config, options, parts, interrupted);
//   absl::Status status = session.Run();
//
// Once welcomed it takes the learner's weights, waits for Start and plays
// until the deadline (wall budgets: the learner's "seconds remaining" on
// parts.clock, checked inside the search between traces), its modeled
// charges use up the budget left, the learner says Stop (CPU budgets,
// SIGTERM of the learner) or `interrupted()`. The episode cut short is sent
// marked unfinished. A learner silent for learner_timeout_s, or a refusal,
// is an error; the refusal's reason names the setting that differs.
//
// The link holds what the learner said (its welcome, budget, stop, the
// batches it has not acknowledged); the session decides what to play and
// when, and owns the network the learner's weights go into. Everything else
// it touches is passed in (ActorParts), so a test plays the learner over an
// inproc:// socket with a SimulatedClock.
#ifndef PONDER_ACTOR_ACTOR_SESSION_H_
#define PONDER_ACTOR_ACTOR_SESSION_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/functional/function_ref.h"
#include "absl/status/status.h"
#include "actor/episode_player.h"
#include "actor/episode_targets.h"
#include "actor/learner_link.h"
#include "actor/slot_player_factory.h"
#include "budget/cost_profile.h"
#include "budget/operation_counts.h"
#include "budget/time_ledger.h"
#include "common/clock.h"
#include "common/rate_limited_log.h"
#include "net/network.h"
#include "proto/ponder.pb.h"
#include "settings/experiment_config.h"
#include "transport/socket.h"
#include "transport/wire_shape.h"

namespace ponder {

struct ActorOptions {
  std::string connect;               // required, e.g. "tcp://host:5555"
  std::string name;                  // empty: hostname-pid (RunActor)
  SocketSecurity security;           // CURVE keys, or none
  double connect_timeout_s = 120.0;  // waiting for a learner to answer
  double learner_timeout_s = 300.0;  // see LearnerLinkOptions
  int max_unacked_batches = 4;       // batches in flight before waiting
  // Samples per SampleBatch; 0: as many as one message holds
  // (WireShape::max_part_samples). Not a flag: tests lower it to send an
  // episode in several parts.
  int max_part_samples = 0;
  double poll_every_s = 0.005;  // inbox checks during the search
  // Ledger reports while playing: frequent under a CPU budget, which the
  // learner sums from them.
  double report_every_wall_s = 1.0;
  double report_every_cpu_s = 0.05;
};

// What a session works with; the pointers must outlive it.
struct ActorParts {
  Clock* clock = nullptr;
  Socket* socket = nullptr;  // a DEALER connected to the learner
  WireShape shape;
  SlotPlayerFactory* players = nullptr;
};

class ActorSession {
 public:
  ActorSession(const ExperimentConfig& config, const ActorOptions& options,
               const ActorParts& parts, absl::FunctionRef<bool()> interrupted);

  // The whole conversation: the handshake, the weights, Start, the episodes
  // and the final ledger report.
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
    return link_->stopped() || interrupted_() ||
           (link_->budget().ChecksWithinEpisodes() && ShareSpent());
  }
  // Whether this actor's share of the budget is spent: its deadline passed,
  // or its modeled charges used up what the learner last said was left
  // (never, for a CPU budget).
  bool ShareSpent() const {
    return link_->budget().ShareSpent(player_->counts());
  }
  double ModeledSeconds() const {
    return link_->budget().Charged(player_->counts());
  }

  const ExperimentConfig& config_;
  const ActorOptions& options_;
  ActorParts parts_;
  absl::FunctionRef<bool()> interrupted_;
  TimeLedger ledger_;
  RateLimitedLog clamp_log_;  // value targets clamped into the wire's bound
  std::string name_;

  std::unique_ptr<LearnerLink> link_;
  std::optional<PolicyValueNetwork> network_;
  std::unique_ptr<EpisodePlayer> player_;

  std::optional<uint64_t> held_version_;
  uint64_t next_sequence_ = 1;
  double next_poll_ = 0.0;
  double next_report_ = 0.0;
  double poll_seconds_ = 0.0;  // messaging time spent inside the search
  absl::Status play_error_;
};

}  // namespace ponder

#endif  // PONDER_ACTOR_ACTOR_SESSION_H_
