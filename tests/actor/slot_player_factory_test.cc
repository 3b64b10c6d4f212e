// The player a factory makes for a slot: the settings' episode cap and
// planning rule, and seed streams of the slot's own.
#include "actor/slot_player_factory.h"

#include <memory>
#include <optional>
#include <vector>

#include "common/clock.h"
#include "gtest/gtest.h"
#include "net/network.h"

namespace ponder {
namespace {

class SlotPlayerFactoryTest : public testing::Test {
 protected:
  void SetUp() override {
    config_.env = {"cartpole", {}};
    config_.n_mcts = 3;
    config_.seed = 11;
    absl::StatusOr<PolicyValueNetwork> network =
        PolicyValueNetwork::Create({.observation_size = 4,
                                    .num_actions = 2,
                                    .hidden_units = 8,
                                    .hidden_layers = 1},
                                   0);
    ASSERT_TRUE(network.ok());
    network_.emplace(*std::move(network));
  }

  // The actions of the first episode of a fresh player of `slot`.
  std::vector<int> FirstEpisode(uint64_t slot) {
    absl::StatusOr<SlotPlayerFactory> players =
        SlotPlayerFactory::Create(config_, &clock_);
    EXPECT_TRUE(players.ok()) << players.status();
    if (!players.ok()) return {};
    absl::StatusOr<std::unique_ptr<EpisodePlayer>> player =
        players->Make(slot, &*network_);
    EXPECT_TRUE(player.ok()) << player.status();
    if (!player.ok()) return {};
    absl::StatusOr<EpisodeResult> episode =
        (*player)->Play([] { return false; });
    EXPECT_TRUE(episode.ok()) << episode.status();
    if (!episode.ok()) return {};
    std::vector<int> actions;
    for (const StepRecord& step : episode->steps) {
      EXPECT_EQ(step.traces, config_.n_mcts);
      actions.push_back(step.action);
    }
    return actions;
  }

  ExperimentConfig config_;
  SimulatedClock clock_;
  std::optional<PolicyValueNetwork> network_;
};

TEST_F(SlotPlayerFactoryTest, EachSlotPlaysItsOwnStreamsTheSameEachTime) {
  const std::vector<int> slot0 = FirstEpisode(0);
  const std::vector<int> slot1 = FirstEpisode(1);
  EXPECT_EQ(FirstEpisode(0), slot0);
  EXPECT_NE(slot1, slot0);
}

TEST_F(SlotPlayerFactoryTest, EpisodesEndAtTheConfiguredCap) {
  // Sooner than any pole falls; the search's copies of the environment
  // have no cap.
  config_.env = {"cartpole", {{"time_limit", "5"}}};
  EXPECT_EQ(FirstEpisode(0).size(), 5u);
}

TEST_F(SlotPlayerFactoryTest, AnUnknownEnvironmentFailsAtCreate) {
  config_.env = {"nosuchenv", {}};
  EXPECT_FALSE(SlotPlayerFactory::Create(config_, &clock_).ok());
}

}  // namespace
}  // namespace ponder
