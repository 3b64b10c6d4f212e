// The environment flags shared by every subcommand that makes an environment:
// --env, --time_limit, --reward, --episode, --env_options (see
// envs/registry.h), and the --seed every seeded command reads as
// absl::GetFlag(FLAGS_seed). They are
// rows of the experiment settings' table, defined with the other experiment
// flags in cli/experiment_flags.cc.
#ifndef PONDER_CLI_ENV_FLAGS_H_
#define PONDER_CLI_ENV_FLAGS_H_

#include <cstdint>

#include "absl/flags/declare.h"
#include "absl/status/statusor.h"
#include "envs/registry.h"

ABSL_DECLARE_FLAG(uint64_t, seed);

namespace ponder::cli {

// The EnvConfig the flags describe; only flags given explicitly become
// options, so each environment applies its own defaults. Fails, naming the
// flag, on an empty --env.
absl::StatusOr<EnvConfig> EnvConfigFromFlags();

// Whether --seed was given explicitly (rather than left at its default).
bool SeedGiven();

}  // namespace ponder::cli

#endif  // PONDER_CLI_ENV_FLAGS_H_
