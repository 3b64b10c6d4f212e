#include "actor/slot_player_factory.h"

#include <utility>

#include "common/seed_mix.h"
#include "common/status_macros.h"
#include "planning/planning_rules.h"

namespace ponder {

absl::StatusOr<SlotPlayerFactory> SlotPlayerFactory::Create(
    const ExperimentConfig& config, const Clock* clock) {
  PONDER_ASSIGN_OR_RETURN(EpisodeEnvironments envs,
                          MakeEpisodeEnvironments(config.env));
  return SlotPlayerFactory(config, clock, std::move(envs));
}

absl::StatusOr<std::unique_ptr<EpisodePlayer>> SlotPlayerFactory::Make(
    uint64_t slot, Evaluator* evaluator) {
  EpisodePlayerOptions player_options;
  player_options.time_limit = envs_.time_limit;
  player_options.mcts.argmax_action = config_->argmax_actions;
  player_options.exploration = {config_->c_start, config_->c_end,
                                config_->c_decay_steps};
  PONDER_ASSIGN_OR_RETURN(rule_,
                          MakePlanningRule(config_->planning, config_->n_mcts,
                                           envs_.real->num_actions()));
  return std::make_unique<EpisodePlayer>(
      player_options, envs_.real.get(), envs_.model.get(), evaluator,
      rule_.get(), clock_, SlotSeeds(*config_, slot));
}

PlayerSeeds SlotPlayerFactory::SlotSeeds(const ExperimentConfig& config,
                                         uint64_t slot) {
  // Slot `slot` draws its search from stream 2 * slot and its episode
  // resets from stream 2 * slot + 1, so no two actors share a stream.
  return {.search = MixSeed(config.seed, 2 * slot),
          .reset = MixSeed(config.seed, 2 * slot + 1)};
}

}  // namespace ponder
