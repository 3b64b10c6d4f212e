#include "experiment/paper_defaults.h"

#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/status_macros.h"
#include "envs/registry.h"

namespace ponder {

absl::StatusOr<ExplorationSchedule> PaperExploration(
    std::string_view env_name) {
  absl::StatusOr<const EnvRegistration*> environment =
      FindEnvironment(env_name);
  if (!environment.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "no paper exploration schedule for environment '",
        std::string(env_name),
        "' (known: ", absl::StrJoin(EnvironmentNames(), ", "), ")"));
  }
  const ExplorationDefaults& paper = (*environment)->paper_exploration;
  return ExplorationSchedule{paper.c_start, paper.c_end, paper.c_decay_steps};
}

absl::StatusOr<ExperimentConfig> ExperimentConfigFromTexts(
    const SettingTexts& texts) {
  ExperimentConfig config;
  PONDER_RETURN_IF_ERROR(ApplySettingTexts(texts, &config));
  PONDER_RETURN_IF_ERROR(config.Validate());
  // The exploration settings not given are the paper's for the environment
  // (which are in range).
  auto given = [&texts](const char* name) {
    auto it = texts.find(name);
    return it != texts.end() && !it->second.empty();
  };
  if (!given("c_start") || !given("c_end") || !given("c_decay_steps")) {
    PONDER_ASSIGN_OR_RETURN(ExplorationSchedule paper,
                            PaperExploration(config.env.name));
    if (!given("c_start")) config.c_start = paper.start;
    if (!given("c_end")) config.c_end = paper.end;
    if (!given("c_decay_steps")) config.c_decay_steps = paper.decay_steps;
  }
  return config;
}

}  // namespace ponder
