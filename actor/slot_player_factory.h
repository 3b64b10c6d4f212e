// Makes the episode player of the slot a learner welcomes an actor into,
// from the experiment's settings: the environments, the planning rule, the
// player's options and the slot's seed streams.
//
//   PONDER_ASSIGN_OR_RETURN(SlotPlayerFactory players,
//                           SlotPlayerFactory::Create(config, clock));
//   ...  // the Welcome names the slot
//   PONDER_ASSIGN_OR_RETURN(std::unique_ptr<EpisodePlayer> player,
//                           players.Make(welcome.actor_index(), &network));
//
// The environments are made by Create, so that a bad environment setting
// fails before the actor connects. The player plays in the factory's
// environments and planning rule, so the factory makes one player and must
// outlive it.
#ifndef PONDER_ACTOR_SLOT_PLAYER_FACTORY_H_
#define PONDER_ACTOR_SLOT_PLAYER_FACTORY_H_

#include <cstdint>
#include <memory>
#include <utility>

#include "absl/status/statusor.h"
#include "actor/episode_environments.h"
#include "actor/episode_player.h"
#include "common/clock.h"
#include "net/evaluator.h"
#include "planning/planning_rule.h"
#include "settings/experiment_config.h"

namespace ponder {

class SlotPlayerFactory {
 public:
  // `config` and `clock` must outlive the factory. Errors are the
  // environment registry's.
  static absl::StatusOr<SlotPlayerFactory> Create(
      const ExperimentConfig& config, const Clock* clock);

  // The player of slot `slot`, searching with `evaluator` (which must
  // outlive it). Errors: planning settings out of range.
  absl::StatusOr<std::unique_ptr<EpisodePlayer>> Make(uint64_t slot,
                                                      Evaluator* evaluator);

  // The seeds the player of slot `slot` plays with: episode e of the slot
  // resets its real environment with `reset + e` (PlayerSeeds).
  static PlayerSeeds SlotSeeds(const ExperimentConfig& config, uint64_t slot);

 private:
  SlotPlayerFactory(const ExperimentConfig& config, const Clock* clock,
                    EpisodeEnvironments envs)
      : config_(&config), clock_(clock), envs_(std::move(envs)) {}

  const ExperimentConfig* config_;
  const Clock* clock_;
  EpisodeEnvironments envs_;
  std::unique_ptr<PlanningRule> rule_;
};

}  // namespace ponder

#endif  // PONDER_ACTOR_SLOT_PLAYER_FACTORY_H_
