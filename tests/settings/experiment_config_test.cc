#include "settings/experiment_config.h"

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

bool Mentions(const absl::Status& status, const std::string& text) {
  return std::string(status.message()).find(text) != std::string::npos;
}

TEST(ExperimentConfigTest, DefaultsAreValid) {
  EXPECT_TRUE(ExperimentConfig().Validate().ok());
}

TEST(ExperimentConfigTest, ErrorsNameTheFlag) {
  const std::pair<std::function<void(ExperimentConfig&)>, std::string> cases[] =
      {
          {[](ExperimentConfig& c) { c.n_mcts = 0; }, "--n_mcts"},
          {[](ExperimentConfig& c) { c.budget_seconds = -1; }, "--budget"},
          {[](ExperimentConfig& c) { c.actors = 0; }, "--actors"},
          {[](ExperimentConfig& c) { c.publish_every = 0; }, "--publish_every"},
          {[](ExperimentConfig& c) { c.hidden_layers = 0; },
           "--hidden_layers must be in [1, 1024]"},
          // A billion layers would be laid out before any size check.
          {[](ExperimentConfig& c) { c.hidden_layers = 1000000000; },
           "--hidden_layers must be in [1, 1024]"},
          {[](ExperimentConfig& c) { c.hidden_units = 65537; },
           "--hidden_units must be in [1, 65536]"},
          {[](ExperimentConfig& c) { c.learning_rate = 0; }, "--learning_rate"},
          {[](ExperimentConfig& c) { c.checkpoint_every_seconds = -1; },
           "--checkpoint_every"},
          {[](ExperimentConfig& c) { c.c_end = NAN; }, "--c_end"},
          {[](ExperimentConfig& c) { c.env.name = ""; }, "--env"},
          {[](ExperimentConfig& c) { c.env_file_hash = "0123ABCD0123abcd"; },
           "--env_file_hash must be empty or 16 lowercase hex digits"},
          // What settings require of each other.
          {[](ExperimentConfig& c) { c.replay_capacity = c.batch_size - 1; },
           "--replay_capacity"},
          {[](ExperimentConfig& c) {
             c.budget_kind = BudgetKind::kModeled;
             c.cost_profile = "";
           },
           "--cost_profile"},
      };
  for (const auto& [change, expected] : cases) {
    ExperimentConfig config;
    change(config);
    EXPECT_TRUE(Mentions(config.Validate(), expected)) << expected;
  }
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

// A plugin's build is agreed on, right after the environment; a built-in
// environment has none, and its settings hash is what it was before plugins.
TEST(ExperimentConfigTest, ThePluginsBuildIsAgreedOnWhenThereIsOne) {
  ExperimentConfig builtin;
  for (const Setting& setting : builtin.AgreedSettings()) {
    EXPECT_NE(setting.first, "env_file_hash");
  }
  ExperimentConfig plugin, rebuilt;
  plugin.env.name = rebuilt.env.name = "plugin:./catch.so";
  plugin.env_file_hash = "00000000000000aa";
  rebuilt.env_file_hash = "00000000000000bb";
  ASSERT_GE(plugin.AgreedSettings().size(), 2u);
  EXPECT_EQ(plugin.AgreedSettings()[1],
            (Setting{"env_file_hash", "00000000000000aa"}));
  EXPECT_NE(plugin.SettingsHash(), rebuilt.SettingsHash());
  std::optional<SettingDifference> diff =
      FirstDifference(plugin.AgreedSettings(), rebuilt.AgreedSettings());
  ASSERT_TRUE(diff.has_value());
  EXPECT_EQ(diff->name, "env_file_hash");
}

TEST(ExperimentConfigTest, ResolvingTheFileHashFillsOrChecksIt) {
  ExperimentConfig builtin;
  ASSERT_TRUE(ResolveEnvFileHash(&builtin).ok());
  EXPECT_EQ(builtin.env_file_hash, "");
  builtin.env_file_hash = "00000000000000aa";
  EXPECT_TRUE(Mentions(ResolveEnvFileHash(&builtin), "is built in"));

  ExperimentConfig plugin;
  plugin.env.name = "plugin:" PONDER_EXAMPLES_DIR "/catch.so";
  ASSERT_TRUE(ResolveEnvFileHash(&plugin).ok());
  EXPECT_EQ(plugin.env_file_hash.size(), 16u);
  ExperimentConfig pinned = plugin;
  EXPECT_TRUE(ResolveEnvFileHash(&pinned).ok());
  EXPECT_EQ(pinned, plugin);
  pinned.env_file_hash = "00000000000000aa";
  const absl::Status rebuilt = ResolveEnvFileHash(&pinned);
  EXPECT_TRUE(Mentions(rebuilt, "--env_file_hash=00000000000000aa"));
  EXPECT_TRUE(Mentions(rebuilt, plugin.env_file_hash));
}

TEST(ExperimentConfigTest, MissingSettingIsADifference) {
  std::vector<Setting> mine = {{"a", "1"}, {"b", "2"}};
  std::vector<Setting> theirs = {{"b", "2"}};
  EXPECT_EQ(FirstDifference(mine, theirs)->name, "a");
  EXPECT_EQ(FirstDifference(theirs, mine)->name, "a");
}

}  // namespace
}  // namespace ponder
