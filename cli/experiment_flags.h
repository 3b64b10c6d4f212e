// The experiment settings as flags, shared by `ponder run`, `sweep`,
// `learner` and `actor`: one typed flag per row of the table in
// settings/experiment_settings.h, which gives its name, default and help, read
// into one validated ExperimentConfig.
//
//   Subcommand{..., .flags = ExperimentFlagNames({"bind", "out"}), ...};
//   PONDER_ASSIGN_OR_RETURN(ExperimentConfig config,
//                           ExperimentConfigFromFlags());
//
// --budget and --checkpoint_every are durations (60s, 500s, 2m); an empty
// --checkpoint_every is 10% of the budget; empty --c_start, --c_end and
// --c_decay_steps are the paper's schedule for the environment
// (experiment/paper_defaults.h); --schedule=auto is sync with one actor and
// async with more. --n_mcts is a text flag holding one integer, because
// `ponder sweep` reads the same flag as a comma-separated list.
#ifndef PONDER_CLI_EXPERIMENT_FLAGS_H_
#define PONDER_CLI_EXPERIMENT_FLAGS_H_

#include <initializer_list>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "settings/experiment_config.h"
#include "settings/experiment_settings.h"

namespace ponder::cli {

// Every experiment flag name, in table order.
const std::vector<std::string_view>& ExperimentFlagNames();
// ExperimentFlagNames() followed by `extra`, for a Subcommand's flag list.
std::vector<std::string_view> ExperimentFlagNames(
    std::initializer_list<std::string_view> extra);

// Every setting's text as its flag holds it.
SettingTexts ExperimentFlagTexts();

// The configuration `texts` give (ExperimentConfigFromTexts), refusing an
// unknown environment or option and, for a modeled budget, a cost profile
// that does not load, so that nothing starts with them; with the plugin's
// file hash resolved (ResolveEnvFileHash). Errors name the flag.
absl::StatusOr<ExperimentConfig> CheckedExperimentConfig(
    const SettingTexts& texts);

// CheckedExperimentConfig(ExperimentFlagTexts()).
absl::StatusOr<ExperimentConfig> ExperimentConfigFromFlags();

}  // namespace ponder::cli

#endif  // PONDER_CLI_EXPERIMENT_FLAGS_H_
