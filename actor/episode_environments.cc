#include "actor/episode_environments.h"

#include <string>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "envs/options.h"
#include "envs/registry.h"

namespace ponder {

absl::StatusOr<EpisodeEnvironments> MakeEpisodeEnvironments(
    const EnvConfig& config) {
  EpisodeEnvironments envs;
  // The configured environment's description resolves the default time
  // limit.
  PONDER_ASSIGN_OR_RETURN(const EnvSpec spec, DescribeEnvironment(config));
  envs.time_limit = spec.max_episode_steps;
  EnvConfig unlimited = config;
  unlimited.options["time_limit"] = absl::StrCat(kMaxTimeLimit);
  PONDER_ASSIGN_OR_RETURN(envs.real, MakeEnvironment(unlimited));
  PONDER_ASSIGN_OR_RETURN(envs.model, MakeEnvironment(unlimited));
  return envs;
}

}  // namespace ponder
