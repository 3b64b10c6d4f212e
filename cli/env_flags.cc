#include "cli/env_flags.h"

#include "absl/status/status.h"
#include "cli/flag_values.h"
#include "cli/subcommand.h"
#include "common/status_macros.h"
#include "settings/experiment_settings.h"

namespace ponder::cli {

absl::StatusOr<EnvConfig> EnvConfigFromFlags() {
  SettingTexts texts;
  for (std::string_view name : kEnvFlags) {
    texts[std::string(name)] = FlagValue(name);
  }
  ExperimentConfig config;
  PONDER_RETURN_IF_ERROR(ApplySettingTexts(texts, &config));
  if (config.env.name.empty()) {
    return absl::InvalidArgumentError("--env must name an environment");
  }
  return config.env;
}

bool SeedGiven() { return FlagGivenOnCommandLine("seed"); }

}  // namespace ponder::cli
