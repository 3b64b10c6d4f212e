// The actor process: plays episodes with the search and ships their samples
// to the learner, under the learner's budget.
//
//   ActorOptions options;
//   options.connect = "tcp://learner:5555";
//   absl::Status status = RunActor(config, options, [] { return false; });
//
// The actor talks to its learner through a LearnerLink (actor/learner_link.h;
// the conversation is described in proto/ponder.proto): once welcomed it
// takes the learner's weights, waits for Start and plays until the deadline
// (wall budgets: the learner's "seconds remaining" on this process's clock,
// checked inside the search between traces), its modeled charges use up
// the budget left, the learner says Stop (CPU budgets, SIGTERM of the
// learner) or `interrupted()`. The episode cut short is sent marked
// unfinished. A learner silent for learner_timeout_s, or a refusal, is an
// error; the refusal's reason names the setting that differs.
#ifndef PONDER_ACTOR_ACTOR_PROCESS_H_
#define PONDER_ACTOR_ACTOR_PROCESS_H_

#include <string>

#include "absl/functional/function_ref.h"
#include "absl/status/status.h"
#include "settings/experiment_config.h"
#include "transport/socket.h"

namespace ponder {

struct ActorOptions {
  std::string connect;               // required, e.g. "tcp://host:5555"
  std::string name;                  // empty: hostname-pid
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

absl::Status RunActor(const ExperimentConfig& config,
                      const ActorOptions& options,
                      absl::FunctionRef<bool()> interrupted);

// hostname-pid.
std::string DefaultActorName();

}  // namespace ponder

#endif  // PONDER_ACTOR_ACTOR_PROCESS_H_
