// The actor process: plays episodes with the search and ships their samples
// to the learner, under the learner's budget.
//
//   ActorOptions options;  // actor/actor_session.h
//   options.connect = "tcp://learner:5555";
//   absl::Status status = RunActor(config, options, [] { return false; });
//
// It sets up what an ActorSession works with (actor/actor_session.h: the
// real clock, the socket connected to the learner, the factory of the
// slot's episode player) and runs the session until the learner stops it,
// the budget ends or `interrupted()` turns true.
#ifndef PONDER_ACTOR_ACTOR_PROCESS_H_
#define PONDER_ACTOR_ACTOR_PROCESS_H_

#include <string>

#include "absl/functional/function_ref.h"
#include "absl/status/status.h"
#include "actor/actor_session.h"
#include "settings/experiment_config.h"

namespace ponder {

absl::Status RunActor(const ExperimentConfig& config,
                      const ActorOptions& options,
                      absl::FunctionRef<bool()> interrupted);

// hostname-pid.
std::string DefaultActorName();

}  // namespace ponder

#endif  // PONDER_ACTOR_ACTOR_PROCESS_H_
