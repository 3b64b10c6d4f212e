#include "experiment/paper_defaults.h"

#include <cstdint>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

TEST(PaperExplorationTest, ThePapersSchedulePerEnvironment) {
  const ExplorationSchedule cartpole = PaperExploration("cartpole").value();
  EXPECT_DOUBLE_EQ(cartpole.At(0), 0.8);
  EXPECT_DOUBLE_EQ(cartpole.At(500), 0.05);
  EXPECT_DOUBLE_EQ(PaperExploration("mountaincar")->At(2500), 2.75);
  EXPECT_DOUBLE_EQ(PaperExploration("racecar")->At(1500), 0.05);
  EXPECT_FALSE(PaperExploration("pong").ok());
}

TEST(ExperimentConfigFromTextsTest, ExplorationDefaultsToThePapersForTheEnv) {
  absl::StatusOr<ExperimentConfig> config =
      ExperimentConfigFromTexts({{"env", "mountaincar"}, {"c_end", ""}});
  ASSERT_TRUE(config.ok()) << config.status();
  EXPECT_EQ(config->c_start, 5.0);
  EXPECT_EQ(config->c_end, 0.5);
  EXPECT_EQ(config->c_decay_steps, 5000);

  // What is given stays; the rest is the paper's.
  config = ExperimentConfigFromTexts({{"env", "racecar"}, {"c_start", "2"}});
  ASSERT_TRUE(config.ok()) << config.status();
  EXPECT_EQ(config->c_start, 2.0);
  EXPECT_EQ(config->c_end, 0.05);
  EXPECT_EQ(config->c_decay_steps, 1500);

  // An environment without a paper schedule needs all three.
  EXPECT_FALSE(ExperimentConfigFromTexts({{"env", "pong"}}).ok());
  EXPECT_TRUE(ExperimentConfigFromTexts({{"env", "pong"},
                                         {"c_start", "1"},
                                         {"c_end", "0"},
                                         {"c_decay_steps", "10"}})
                  .ok());
}

TEST(ExperimentConfigFromTextsTest, ReadsToSettingTextsBackExactly) {
  ExperimentConfig config;
  config.env = {"mountaincar", {{"reward", "classic"}}};
  config.seed = (uint64_t{1} << 63) + 1;
  config.budget_seconds = 0.1;
  config.learning_rate = 0.1;
  config.c_start = 1e-5;
  config.checkpoint_every_seconds = 2.5;
  absl::StatusOr<ExperimentConfig> back =
      ExperimentConfigFromTexts(ToSettingTexts(config));
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(*back, config);
}

TEST(ExperimentConfigFromTextsTest, ErrorsNameTheFlag) {
  EXPECT_THAT(ExperimentConfigFromTexts({{"n_mcts", "0"}}).status().message(),
              HasSubstr("--n_mcts must be >= 1"));
  EXPECT_THAT(ExperimentConfigFromTexts({{"budget", "-1s"}}).status().message(),
              HasSubstr("--budget must be a positive duration"));
  EXPECT_THAT(ExperimentConfigFromTexts({{"env", ""}}).status().message(),
              HasSubstr("--env"));
}

}  // namespace
}  // namespace ponder
