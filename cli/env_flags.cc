#include "cli/env_flags.h"

#include <cstdint>
#include <string>

#include "absl/flags/flag.h"
#include "absl/flags/internal/parse.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

ABSL_FLAG(std::string, env, "cartpole",
          "Environment: cartpole, mountaincar or racecar.");
ABSL_FLAG(std::string, time_limit, "",
          "Episode step limit (default: the environment's; cartpole 200 = v0, "
          "500 = v1).");
ABSL_FLAG(std::string, reward, "",
          "MountainCar reward: paper (+1 at goal, -0.005 per step; default) or "
          "classic (-1 per step).");
ABSL_FLAG(std::string, episode, "",
          "RaceCar episode rule: paper (20 steps; default) or upstream "
          "(physics counter > 1000, 21 steps).");
ABSL_FLAG(uint64_t, seed, 1,
          "Random seed; the same seed and inputs give the same results on the "
          "same build.");

namespace ponder::cli {

absl::StatusOr<EnvConfig> EnvConfigFromFlags() {
  EnvConfig config;
  config.name = absl::GetFlag(FLAGS_env);
  if (config.name.empty()) {
    return absl::InvalidArgumentError("--env must name an environment");
  }
  const std::pair<const char*, std::string> optional[] = {
      {"time_limit", absl::GetFlag(FLAGS_time_limit)},
      {"reward", absl::GetFlag(FLAGS_reward)},
      {"episode", absl::GetFlag(FLAGS_episode)},
  };
  for (const auto& [key, value] : optional) {
    if (!value.empty()) config.options[key] = value;
  }
  return config;
}

bool SeedGiven() {
  // Abseil 20220623 has no public way to ask this.
  return absl::flags_internal::WasPresentOnCommandLine("seed");
}

}  // namespace ponder::cli
