// The paper's settings that depend on the environment, and reading an
// experiment's configuration over them.
//
// The paper's code explores with a different schedule of c per environment
// (PaperExploration, from the environment's registration). A configuration read
// from setting texts (ExperimentConfigFromTexts: the flags of a command, the
// settings of a sweep.json) takes it wherever --c_start, --c_end or
// --c_decay_steps is empty or absent; every other setting defaults to
// ExperimentConfig's value.
//
//   PONDER_ASSIGN_OR_RETURN(
//       ExperimentConfig config,
//       ExperimentConfigFromTexts({{"env", "mountaincar"}, {"n_mcts", "32"}}));
//   // config.c_start == 5, the paper's for MountainCar
#ifndef PONDER_EXPERIMENT_PAPER_DEFAULTS_H_
#define PONDER_EXPERIMENT_PAPER_DEFAULTS_H_

#include <string_view>

#include "absl/status/statusor.h"
#include "mcts/exploration.h"
#include "settings/experiment_config.h"
#include "settings/experiment_settings.h"

namespace ponder {

// The per-environment defaults of the paper's code, as each environment
// registers them (envs/env_registration.h), e.g. cartpole 0.8 -> 0.05 over
// 500 steps. An unregistered name is InvalidArgument.
absl::StatusOr<ExplorationSchedule> PaperExploration(std::string_view env_name);

// The validated configuration `texts` give (ApplySettingTexts over the
// defaults, the exploration schedule the paper's for the environment named).
// Errors name the flag. The environment itself is not checked against the
// registry (envs/registry.h) here.
absl::StatusOr<ExperimentConfig> ExperimentConfigFromTexts(
    const SettingTexts& texts);

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_PAPER_DEFAULTS_H_
