#include "common/experiment_config.h"

#include <cstdint>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

bool Mentions(const absl::Status& status, const std::string& text) {
  return std::string(status.message()).find(text) != std::string::npos;
}

TEST(ExperimentConfigTest, DefaultsAreValid) {
  EXPECT_TRUE(ExperimentConfig().Validate().ok());
}

TEST(ExperimentConfigTest, ErrorsNameTheFlag) {
  ExperimentConfig config;
  config.n_mcts = 0;
  EXPECT_TRUE(Mentions(config.Validate(), "--n_mcts"));
  config = ExperimentConfig();
  config.budget_seconds = -1;
  EXPECT_TRUE(Mentions(config.Validate(), "--budget"));
  config = ExperimentConfig();
  config.actors = 0;
  EXPECT_TRUE(Mentions(config.Validate(), "--actors"));
  config = ExperimentConfig();
  config.publish_every = 0;
  EXPECT_TRUE(Mentions(config.Validate(), "--publish_every"));
}

TEST(ExperimentConfigTest, ScheduleDependsOnActorsUnlessSet) {
  ExperimentConfig config;
  EXPECT_EQ(config.ResolvedSchedule(), Schedule::kSync);
  config.actors = 3;
  EXPECT_EQ(config.ResolvedSchedule(), Schedule::kAsync);
  config.schedule = Schedule::kSync;
  EXPECT_EQ(config.ResolvedSchedule(), Schedule::kSync);
}

TEST(ExperimentConfigTest, AutomaticRatiosFollowTheSyncSchedule) {
  ExperimentConfig config;
  // (5000 + 200) / (16 * 200) updates per sample.
  EXPECT_DOUBLE_EQ(config.ResolvedUpdatesPerSample(200), 5200.0 / 3200.0);
  config.updates_per_sample = 2.0;
  EXPECT_DOUBLE_EQ(config.ResolvedUpdatesPerSample(200), 2.0);
  config.budget_seconds = 60;
  EXPECT_DOUBLE_EQ(config.ResolvedCheckpointEvery(), 6.0);
}

TEST(ExperimentConfigTest, HashChangesWithAgreedSettingsOnly) {
  ExperimentConfig a, b;
  EXPECT_EQ(a.SettingsHash(), b.SettingsHash());
  b.budget_seconds = 5;  // the learner's business
  EXPECT_EQ(a.SettingsHash(), b.SettingsHash());
  b.n_mcts = 16;
  EXPECT_NE(a.SettingsHash(), b.SettingsHash());
  std::optional<SettingDifference> diff =
      FirstDifference(a.AgreedSettings(), b.AgreedSettings());
  ASSERT_TRUE(diff.has_value());
  EXPECT_EQ(diff->name, "n_mcts");
  EXPECT_EQ(diff->mine, "8");
  EXPECT_EQ(diff->theirs, "16");
  EXPECT_FALSE(FirstDifference(a.AgreedSettings(), a.AgreedSettings()));
}

TEST(ExperimentConfigTest, MissingSettingIsADifference) {
  std::vector<Setting> mine = {{"a", "1"}, {"b", "2"}};
  std::vector<Setting> theirs = {{"b", "2"}};
  EXPECT_EQ(FirstDifference(mine, theirs)->name, "a");
  EXPECT_EQ(FirstDifference(theirs, mine)->name, "a");
}

TEST(ExperimentConfigTest, JsonRecordsResolvedSettings) {
  ExperimentConfig config;
  config.env.options["time_limit"] = "500";
  Json json = config.ToJson();
  EXPECT_EQ(JsonGet<std::string>(json, "schedule").value(), "sync");
  EXPECT_EQ(JsonGet<std::string>(json, {"env_options", "time_limit"}).value(),
            "500");
  EXPECT_EQ(JsonGet<int>(json, "n_mcts").value(), 8);
}

// Seeds are 64-bit: one above 2^63 (which a double cannot hold) survives
// config.json exactly.
TEST(ExperimentConfigTest, SeedAbove2To63SurvivesJson) {
  ExperimentConfig config;
  config.seed = (uint64_t{1} << 63) + 1;
  absl::StatusOr<Json> parsed = ParseJson(DumpJson(config.ToJson()));
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  EXPECT_EQ(JsonGet<uint64_t>(*parsed, "seed").value(), config.seed);
  EXPECT_THAT(DumpJson(*parsed), HasSubstr("\"seed\":9223372036854775809,"));
}

}  // namespace
}  // namespace ponder
