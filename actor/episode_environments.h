// The pair of environments an episode player needs, and the episode cap.
//
// The search plans in a second instance of the real environment and restores
// the real environment's snapshots into it, so both must have the same
// resolved options (snapshot owners include them). It must also never hit a
// time limit in the middle of a deep trace. Both are therefore made with the
// largest time limit, and the configured one is returned separately for the
// episode player to apply, as the paper's agent loop does:
//
//   PONDER_ASSIGN_OR_RETURN(EpisodeEnvironments envs,
//                           MakeEpisodeEnvironments(config));
//   EpisodePlayerOptions options{.time_limit = envs.time_limit};
//   EpisodePlayer player(options, envs.real.get(), envs.model.get(), ...);
#ifndef PONDER_ACTOR_EPISODE_ENVIRONMENTS_H_
#define PONDER_ACTOR_EPISODE_ENVIRONMENTS_H_

#include <memory>

#include "absl/status/statusor.h"
#include "common/env_config.h"
#include "envs/environment.h"

namespace ponder {

struct EpisodeEnvironments {
  std::unique_ptr<Environment> real;   // the world acted in
  std::unique_ptr<Environment> model;  // the search's copy
  int time_limit = 0;                  // the configured episode cap
};

// Errors are the registry's (unknown name, bad option).
absl::StatusOr<EpisodeEnvironments> MakeEpisodeEnvironments(
    const EnvConfig& config);

}  // namespace ponder

#endif  // PONDER_ACTOR_EPISODE_ENVIRONMENTS_H_
