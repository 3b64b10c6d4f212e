#include "settings/experiment_settings.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Pair;

// Every field away from its default, with values whose text is easy to get
// wrong: a seed above 2^63 (no double holds it), 0.1 and 1e-5, a double that
// needs 17 digits, durations below a second, environment options.
ExperimentConfig EveryFieldChanged() {
  ExperimentConfig config;
  config.env = {"mountaincar",
                {{"time_limit", "300"},
                 {"reward", "classic"},
                 {"episode", "upstream"},
                 {"options", "rows=8"}}};
  config.env_file_hash = "0123456789abcdef";
  config.seed = (uint64_t{1} << 63) + 1;
  config.n_mcts = 32;
  config.planning = {.rule = "kl",
                     .paper_base = 8,
                     .paper_min = 4,
                     .paper_max = 40,
                     .visit_cap_min = 3,
                     .kl_threshold = 0.25,
                     .kl_pace = 0.5,
                     .kl_bank = 0.5,
                     .pcr = {.full_probability = 0.5,
                             .cheap_ratio = 0.25,
                             .cheap_value_weight = 0.5},
                     .gumbel = {.considered_actions = 4,
                                .c_visit = 10.0,
                                .c_scale = 0.5,
                                .spread_floor = 0.25}};
  config.budget_seconds = 0.1;
  config.budget_kind = BudgetKind::kModeled;
  config.cost_profile = "native";
  config.schedule = Schedule::kAsync;
  config.actors = 3;
  config.hidden_units = 64;
  config.hidden_layers = 3;
  config.learning_rate = 0.1;
  config.adam_epsilon = 1e-8;
  config.max_global_norm = 0.1 + 0.2;  // 0.30000000000000004
  config.batch_size = 32;
  config.replay_capacity = 1000;
  config.c_start = 1e-5;
  config.c_end = 0.0;
  config.c_decay_steps = int64_t{1} << 40;
  config.argmax_actions = true;
  config.value_target = ValueTarget::kReturn;
  config.updates_per_sample = 2.5;
  config.publish_every = 7;
  config.max_weights_lag = 3;
  config.checkpoint_every_seconds = 1e-5;
  return config;
}

TEST(ExperimentSettingsTest, TheTestConfigChangesEverySetting) {
  const ExperimentConfig changed = EveryFieldChanged();
  ASSERT_TRUE(changed.Validate().ok()) << changed.Validate();
  for (const ExperimentSetting& setting : ExperimentSettings()) {
    EXPECT_NE(setting.text(changed), setting.text(ExperimentConfig()))
        << setting.name;
  }
}

TEST(ExperimentSettingsTest, FlagArgsReadBackExactly) {
  const ExperimentConfig config = EveryFieldChanged();
  const std::vector<std::string> args = ToFlagArgs(config);
  ASSERT_EQ(args.size(), ExperimentSettings().size());
  ExperimentConfig back;
  ASSERT_TRUE(ApplyFlagArgs(args, &back).ok());
  EXPECT_EQ(back, config);

  // The defaults too, and each setting on its own.
  ExperimentConfig defaults;
  ASSERT_TRUE(ApplyFlagArgs(ToFlagArgs(ExperimentConfig()), &defaults).ok());
  EXPECT_EQ(defaults, ExperimentConfig());
  for (const ExperimentSetting& setting : ExperimentSettings()) {
    ExperimentConfig one;
    ASSERT_TRUE(setting.parse(setting.text(config), &one).ok());
    EXPECT_EQ(setting.text(one), setting.text(config)) << setting.name;
  }
}

TEST(ExperimentSettingsTest, TextsAreTheFlagsSyntax) {
  const SettingTexts texts = ToSettingTexts(EveryFieldChanged());
  const std::pair<const char*, const char*> expected[] = {
      {"env", "mountaincar"},
      {"time_limit", "300"},
      {"env_options", "rows=8"},
      {"env_file_hash", "0123456789abcdef"},
      {"seed", "9223372036854775809"},
      {"budget", "100ms"},
      {"budget_kind", "modeled"},
      {"schedule", "async"},
      {"learning_rate", "0.1"},
      {"max_global_norm", "0.30000000000000004"},
      {"c_start", "1e-05"},
      {"argmax_actions", "true"},
      {"value_target", "return"},
      {"checkpoint_every", "10us"},
      {"planning", "kl"},
      {"kl_threshold", "0.25"},
  };
  for (const auto& [name, text] : expected) EXPECT_EQ(texts.at(name), text);

  // Empty where empty means the default.
  const SettingTexts defaults = ToSettingTexts(ExperimentConfig());
  EXPECT_EQ(defaults.at("time_limit"), "");
  EXPECT_EQ(defaults.at("env_options"), "");
  EXPECT_EQ(defaults.at("env_file_hash"), "");
  EXPECT_EQ(defaults.at("schedule"), "auto");
  EXPECT_EQ(defaults.at("checkpoint_every"), "");
  EXPECT_EQ(defaults.at("budget"), "1m");
}

TEST(ExperimentSettingsTest, FlagDefaultsAreTheConfigDefaults) {
  for (const ExperimentSetting& setting : ExperimentSettings()) {
    const bool by_environment = setting.name == "c_start" ||
                                setting.name == "c_end" ||
                                setting.name == "c_decay_steps";
    EXPECT_EQ(setting.flag_default,
              by_environment ? "" : setting.text(ExperimentConfig()))
        << setting.name;
    EXPECT_FALSE(setting.help.empty()) << setting.name;
  }
}

TEST(ExperimentSettingsTest, EmptyTextsMeanTheDefault) {
  ExperimentConfig config = EveryFieldChanged();
  ASSERT_TRUE(ApplySettingTexts({{"time_limit", ""},
                                 {"schedule", "auto"},
                                 {"checkpoint_every", ""},
                                 {"c_start", ""},
                                 {"c_decay_steps", ""}},
                                &config)
                  .ok());
  EXPECT_FALSE(config.env.options.contains("time_limit"));
  EXPECT_TRUE(config.env.options.contains("reward"));
  EXPECT_FALSE(config.schedule.has_value());
  EXPECT_EQ(config.checkpoint_every_seconds, 0.0);
  // The exploration settings keep their value: their default is the
  // environment's (experiment/paper_defaults.h).
  EXPECT_EQ(config.c_start, 1e-5);
  EXPECT_EQ(config.c_decay_steps, int64_t{1} << 40);
}

TEST(ExperimentSettingsTest, BadTextsNameTheFlagAndWhatItTakes) {
  const std::pair<SettingTexts, std::string> cases[] = {
      {{{"budget", "soon"}},
       "--budget must be a duration such as 60s, 500s or 2m (got 'soon')"},
      {{{"budget_kind", "moon"}},
       "--budget_kind must be wall, cpu or modeled (got 'moon')"},
      {{{"schedule", "sometimes"}}, "--schedule must be sync, async or auto"},
      {{{"value_target", "both"}}, "--value_target must be search or return"},
      {{{"n_mcts", "many"}}, "--n_mcts must be an integer (got 'many')"},
      {{{"n_mcts", "1,2"}}, "--n_mcts must be an integer"},
      {{{"seed", "-1"}}, "--seed must be an integer >= 0"},
      {{{"c_start", "high"}}, "--c_start must be a number"},
      {{{"time_limit", "long"}}, "--time_limit must be an integer"},
      {{{"argmax_actions", "maybe"}}, "--argmax_actions must be true or false"},
      {{{"warp", "9"}}, "--warp is not an experiment setting"},
      {{{"planning", "adaptive"}},
       "--planning must be fixed, paper, visit_cap, kl, pcr or gumbel (got "
       "'adaptive')"},
  };
  for (const auto& [texts, expected] : cases) {
    ExperimentConfig config;
    absl::Status status = ApplySettingTexts(texts, &config);
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << expected;
    EXPECT_THAT(status.message(), HasSubstr(expected));
  }
  ExperimentConfig config;
  EXPECT_THAT(ApplyFlagArgs({"budget=1s"}, &config).message(),
              HasSubstr("--name=value"));
}

TEST(ExperimentSettingsTest, HelpListsTheRegisteredEnvironmentsAndRules) {
  EXPECT_EQ(FindExperimentSetting("env")->help,
            "Environment: acrobot, cartpole, mountaincar, racecar, or "
            "plugin:PATH.so, a C plugin (docs/environments.md).");
  EXPECT_EQ(FindExperimentSetting("planning")->help,
            "How many traces each real step gets: fixed (--n_mcts every "
            "step), paper (the original's variance rule), visit_cap (--n_mcts "
            "minus the visits the tree kept), kl (stop when the root's visits "
            "settle, paced to a mean of --n_mcts), pcr or gumbel "
            "(docs/planning.md).");
  EXPECT_THAT(FindExperimentSetting("kl_bank")->help,
              HasSubstr("--planning=kl: saved traces"));
}

TEST(ExperimentSettingsTest, AgreedSettingsAreTodaysSetInTodaysText) {
  // These names and texts make the settings hash; an actor and a learner of
  // different builds agree only if they stay.
  EXPECT_THAT(
      ExperimentConfig().AgreedSettings(),
      ElementsAre(Pair("env", "cartpole"), Pair("seed", "1"),
                  Pair("n_mcts", "8"), Pair("planning", "fixed"),
                  Pair("paper_base", "16"), Pair("paper_min", "9"),
                  Pair("paper_max", "64"), Pair("visit_cap_min", "1"),
                  Pair("kl_threshold", "0.001"), Pair("kl_pace", "0.1"),
                  Pair("kl_bank", "2"), Pair("pcr_full_probability", "0.25"),
                  Pair("pcr_cheap_ratio", "0.16666666666666666"),
                  Pair("pcr_cheap_value_weight", "1"),
                  Pair("gumbel_considered_actions", "16"),
                  Pair("gumbel_c_visit", "50"), Pair("gumbel_c_scale", "1"),
                  Pair("gumbel_spread_floor", "0"), Pair("hidden_units", "256"),
                  Pair("hidden_layers", "2"), Pair("c_start", "0.8"),
                  Pair("c_end", "0.05"), Pair("c_decay_steps", "500"),
                  Pair("argmax_actions", "false"),
                  Pair("value_target", "search")));
  // The environment with its options.
  EXPECT_EQ(EveryFieldChanged().AgreedSettings().front().second,
            "mountaincar:episode=upstream,options=rows=8,reward=classic,"
            "time_limit=300");
  ExperimentConfig other;
  other.env.options["reward"] = "classic";
  EXPECT_NE(other.SettingsHash(), ExperimentConfig().SettingsHash());
}

TEST(ExperimentSettingsTest, JsonReadsBackExactly) {
  const ExperimentConfig config = EveryFieldChanged();
  absl::StatusOr<Json> parsed = ParseJson(DumpJson(SettingsToJson(config)));
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  absl::StatusOr<ExperimentConfig> back = SettingsFromJson(*parsed);
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(*back, config);

  absl::StatusOr<ExperimentConfig> defaults =
      SettingsFromJson(SettingsToJson(ExperimentConfig()));
  ASSERT_TRUE(defaults.ok()) << defaults.status();
  EXPECT_EQ(*defaults, ExperimentConfig());
}

// Numbers as numbers (a seed above 2^63 exactly), names as strings,
// durations as seconds, unset as null.
TEST(ExperimentSettingsTest, JsonIsTyped) {
  const std::string text = DumpJson(SettingsToJson(EveryFieldChanged()));
  for (const char* expected :
       {"\"env\":\"mountaincar\"", "\"time_limit\":300",
        "\"reward\":\"classic\"", "\"seed\":9223372036854775809,",
        "\"budget_s\":0.1,", "\"budget_kind\":\"modeled\"",
        "\"schedule\":\"async\"", "\"adam_epsilon\":1e-08",
        "\"c_decay_steps\":1099511627776", "\"argmax_actions\":true",
        "\"value_target\":\"return\"", "\"checkpoint_every_s\":1e-05"}) {
    EXPECT_THAT(text, HasSubstr(expected));
  }
  const std::string defaults = DumpJson(SettingsToJson(ExperimentConfig()));
  EXPECT_THAT(defaults, HasSubstr("\"time_limit\":null"));
  EXPECT_THAT(defaults, HasSubstr("\"schedule\":null"));
  EXPECT_THAT(defaults, HasSubstr("\"checkpoint_every_s\":null"));
}

TEST(ExperimentSettingsTest, BadJsonNamesTheKey) {
  Json missing = SettingsToJson(ExperimentConfig());
  missing.erase("n_mcts");
  EXPECT_THAT(SettingsFromJson(missing).status().message(),
              HasSubstr("'n_mcts'"));
  Json unknown = SettingsToJson(ExperimentConfig());
  unknown["warp"] = 9;
  EXPECT_THAT(SettingsFromJson(unknown).status().message(),
              HasSubstr("'warp'"));
  Json mistyped = SettingsToJson(ExperimentConfig());
  mistyped["seed"] = "one";
  EXPECT_THAT(SettingsFromJson(mistyped).status().message(),
              HasSubstr("'seed'"));
  mistyped = SettingsToJson(ExperimentConfig());
  mistyped["budget_kind"] = "moon";
  EXPECT_THAT(SettingsFromJson(mistyped).status().message(),
              HasSubstr("key 'budget_kind' must be wall, cpu or modeled"));
}

}  // namespace
}  // namespace ponder
