#include "experiment/sweep_config.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "experiment/sweep_presets.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "settings/experiment_settings.h"

namespace ponder {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(ParseNmctsListTest, SortsAndDeduplicates) {
  absl::StatusOr<std::vector<int>> values = ParseNmctsList("16, 1,4,16");
  ASSERT_TRUE(values.ok()) << values.status();
  EXPECT_THAT(*values, ElementsAre(1, 4, 16));
}

TEST(ParseNmctsListTest, RefusesBadEntriesNamingTheFlag) {
  for (const char* bad : {"", "0", "1,x", "4,-2", "1,,2"}) {
    absl::StatusOr<std::vector<int>> values = ParseNmctsList(bad);
    ASSERT_FALSE(values.ok()) << bad;
    EXPECT_THAT(values.status().message(), HasSubstr("--n_mcts")) << bad;
  }
}

TEST(SweepConfigTest, RunsCoverTheGridInOrder) {
  SweepConfig spec;
  spec.n_mcts = {2, 8};
  spec.seeds = {1, 2};
  std::vector<std::string> names;
  for (const SweepRun& run : spec.Runs()) names.push_back(run.Name());
  EXPECT_THAT(names, ElementsAre("n2-s1", "n2-s2", "n8-s1", "n8-s2"));
}

TEST(SweepConfigTest, JsonRoundTrip) {
  SweepConfig spec{.n_mcts = {1, 4},
                   .seeds = {1, 2, 3},
                   .settings = {{"env", "cartpole"}, {"budget", "20s"}}};
  // SettingArgs() lists them for results.md.
  absl::StatusOr<Json> parsed = ParseJson(DumpJson(spec.ToJson()));
  ASSERT_TRUE(parsed.ok());
  absl::StatusOr<SweepConfig> back = SweepConfig::FromJson(*parsed);
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->n_mcts, spec.n_mcts);
  EXPECT_EQ(back->seeds, spec.seeds);
  EXPECT_EQ(back->settings, spec.settings);
  EXPECT_THAT(spec.SettingArgs(),
              ElementsAre("--budget=20s", "--env=cartpole"));
}

TEST(CheckSameSettingsTest, NamesTheDifferingSetting) {
  SweepConfig stored;
  stored.settings = {{"env", "cartpole"}, {"budget", "20s"}};
  SweepConfig current = stored;
  EXPECT_TRUE(CheckSameSettings(stored, current).ok());
  current.n_mcts = {1, 2, 3};  // the grid may grow
  current.seeds = {1, 2, 3, 4, 5, 6, 7};
  EXPECT_TRUE(CheckSameSettings(stored, current).ok());

  current.settings["budget"] = "30s";
  absl::Status status = CheckSameSettings(stored, current);
  EXPECT_THAT(status.message(), HasSubstr("--budget=20s"));
  EXPECT_THAT(status.message(), HasSubstr("--budget=30s"));

  current = stored;
  current.settings["reward"] = "classic";
  EXPECT_THAT(CheckSameSettings(stored, current).message(),
              HasSubstr("--reward=classic"));
}

TEST(SweepConfigTest, RunsShareTheBaseButNmctsAndSeed) {
  ExperimentConfig base;
  base.env = {"mountaincar", {}};
  base.budget_seconds = 20;
  const SweepConfig spec =
      SweepConfigFor(base, {.n_mcts = {2, 8}, .seeds = {1, 2, 3}});
  EXPECT_THAT(spec.n_mcts, ElementsAre(2, 8));
  EXPECT_THAT(spec.seeds, ElementsAre(1, 2, 3));
  EXPECT_EQ(spec.settings.at("env"), "mountaincar");
  EXPECT_EQ(spec.settings.at("budget"), "20s");
  EXPECT_FALSE(spec.settings.contains("n_mcts"));
  EXPECT_FALSE(spec.settings.contains("seed"));
  absl::StatusOr<ExperimentConfig> run = SweepRun{8, 3}.ConfigFrom(base);
  ASSERT_TRUE(run.ok()) << run.status();
  EXPECT_EQ(run->n_mcts, 8);
  EXPECT_EQ(run->seed, 3u);
  EXPECT_EQ(run->env, base.env);
  EXPECT_EQ(ToFlagArgs(*run),
            ToFlagArgs(*SweepRun{8, 3, "fixed"}.ConfigFrom(base)));
}

TEST(SweepConfigTest, TheGridOrderIsRulesThenNmctsThenSeeds) {
  SweepConfig spec;
  spec.n_mcts = {4, 8};
  spec.seeds = {1, 2};
  spec.planning = {"fixed", "paper", "kl"};
  std::vector<std::string> names;
  for (const SweepRun& run : spec.Runs()) names.push_back(run.Name());
  // The example of sweep_config.h, which documents the order.
  EXPECT_THAT(names, ElementsAre("n4-s1", "n4-s2", "n8-s1", "n8-s2", "paper-s1",
                                 "paper-s2", "kl-n4-s1", "kl-n4-s2", "kl-n8-s1",
                                 "kl-n8-s2"));
  EXPECT_EQ(spec.Runs()[4].n_mcts, 0);  // paper sets its own traces
  EXPECT_EQ(spec.Runs()[9].planning, "kl");
}

TEST(SweepConfigTest, AnOlderSweepJsonWithoutRulesIsFixedOnly) {
  absl::StatusOr<Json> json =
      ParseJson(R"({"n_mcts": [1, 8], "seeds": 2, "settings": {}})");
  ASSERT_TRUE(json.ok());
  absl::StatusOr<SweepConfig> spec = SweepConfig::FromJson(*json);
  ASSERT_TRUE(spec.ok()) << spec.status();
  EXPECT_THAT(spec->planning, ElementsAre("fixed"));
  EXPECT_EQ(spec->Runs()[0].Name(), "n1-s1");

  SweepConfig rules = *spec;
  rules.planning = {"fixed", "kl"};
  absl::StatusOr<SweepConfig> back =
      SweepConfig::FromJson(*ParseJson(DumpJson(rules.ToJson())));
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->planning, rules.planning);
}

TEST(ParsePlanningListTest, KeepsTheOrderAndRefusesBadNames) {
  absl::StatusOr<std::vector<std::string>> rules =
      ParsePlanningList("kl, fixed,kl,visit_cap");
  ASSERT_TRUE(rules.ok()) << rules.status();
  EXPECT_THAT(*rules, ElementsAre("kl", "fixed", "visit_cap"));
  for (const char* bad : {"", "fixed,", "KL", "kl/../x", "a b"}) {
    absl::StatusOr<std::vector<std::string>> parsed = ParsePlanningList(bad);
    ASSERT_FALSE(parsed.ok()) << bad;
    EXPECT_THAT(parsed.status().message(),
                HasSubstr("--planning must be a comma-separated list of rule "
                          "names (fixed, paper, visit_cap, kl, pcr, gumbel)"))
        << bad;
  }
}

TEST(SweepRunTest, AnUnknownRuleIsRefusedByName) {
  absl::StatusOr<ExperimentConfig> config =
      SweepRun{.n_mcts = 8, .seed = 1, .planning = "adaptive"}.ConfigFrom(
          ExperimentConfig());
  EXPECT_THAT(config.status().message(),
              HasSubstr("--planning=adaptive: this binary cannot run it"));
}

TEST(CheckSameGridTest, AnIndexNeedsTheSameGrid) {
  SweepConfig stored{.n_mcts = {1, 8}, .seeds = {1, 2}};
  SweepConfig current = stored;
  EXPECT_TRUE(CheckSameGrid(stored, current).ok());
  current.seeds = {1, 2, 3};
  EXPECT_THAT(CheckSameGrid(stored, current).message(), HasSubstr("--seeds=2"));
  current = stored;
  current.planning = {"fixed", "kl"};
  EXPECT_THAT(CheckSameGrid(stored, current).message(),
              HasSubstr("--planning=fixed,kl"));
}

// A sweep.json written before the settings were one table holds the flags'
// texts as given: empty exploration settings, budgets in seconds, and none of
// the network's or trainer's settings. It still compares equal to the same
// sweep today.
TEST(CheckSameSettingsTest, OlderTextsOfTheSameSettingsAgree) {
  SweepConfig stored;
  stored.settings = {{"env", "cartpole"},
                     {"budget", "500s"},
                     {"budget_kind", "modeled"},
                     {"c_start", ""},
                     {"c_end", ""},
                     {"c_decay_steps", ""},
                     {"checkpoint_every", ""},
                     {"schedule", "auto"},
                     {"time_limit", ""},
                     {"updates_per_sample", "0"}};
  ExperimentConfig base;
  base.budget_seconds = 500;
  base.budget_kind = BudgetKind::kModeled;
  const SweepConfig current =
      SweepConfigFor(base, {.n_mcts = {1}, .seeds = {1}});
  EXPECT_EQ(current.settings.at("budget"), "8m20s");
  EXPECT_EQ(current.settings.at("c_start"), "0.8");
  EXPECT_TRUE(CheckSameSettings(stored, current).ok())
      << CheckSameSettings(stored, current);

  stored.settings["c_start"] = "1";
  EXPECT_THAT(CheckSameSettings(stored, current).message(),
              HasSubstr("--c_start=1 but this command has --c_start=0.8"));
  stored.settings["c_start"] = "sometimes";
  EXPECT_THAT(CheckSameSettings(stored, current).message(),
              HasSubstr("--c_start must be a number"));
}

TEST(ParseSeedsTest, ACountARangeOrAList) {
  EXPECT_THAT(*ParseSeeds("3"), ElementsAre(1, 2, 3));
  EXPECT_THAT(*ParseSeeds("4-6"), ElementsAre(4, 5, 6));
  EXPECT_THAT(*ParseSeeds("7-7"), ElementsAre(7));
  EXPECT_THAT(*ParseSeeds("7,1, 3,7"), ElementsAre(1, 3, 7));
  for (const char* bad :
       {"", "0", "6-4", "0-2", "a", "1,,2", "1-", "2-x", "1,0"}) {
    absl::StatusOr<std::vector<int>> seeds = ParseSeeds(bad);
    ASSERT_FALSE(seeds.ok()) << bad;
    EXPECT_THAT(seeds.status().message(), HasSubstr("--seeds")) << bad;
  }
}

TEST(SweepConfigTest, SeedsTextReadsBackAsTheSameSeeds) {
  for (const std::vector<int>& seeds :
       {std::vector<int>{1, 2, 3}, {4, 5, 6}, {1, 3, 7}, {5}}) {
    SweepConfig spec{.seeds = seeds};
    EXPECT_THAT(*ParseSeeds(spec.SeedsText()), ::testing::ContainerEq(seeds))
        << spec.SeedsText();
  }
  EXPECT_EQ((SweepConfig{.seeds = {1, 2, 3}}.SeedsText()), "3");
  EXPECT_EQ((SweepConfig{.seeds = {4, 5, 6}}.SeedsText()), "4-6");
}

// Seeds 1..N stay a count in sweep.json, as every sweep wrote them before
// seeds could be chosen; other seeds, rules' own lists and axes are kept.
TEST(SweepConfigTest, JsonKeepsSeedListsAxesAndRuleLists) {
  EXPECT_EQ(DumpJson(SweepConfig{.n_mcts = {1}, .seeds = {1, 2}}.ToJson()),
            R"({"n_mcts":[1],"seeds":2,"planning":["fixed"],"settings":{}})");
  SweepConfig spec{.n_mcts = {1, 4},
                   .seeds = {11, 12, 20},
                   .planning = {"fixed", "kl"},
                   .rule_n_mcts = {{"kl", {8}}},
                   .grid = {{"learning_rate", {"0.01", "0.001"}}}};
  absl::StatusOr<SweepConfig> back =
      SweepConfig::FromJson(*ParseJson(DumpJson(spec.ToJson())));
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_THAT(back->seeds, ElementsAre(11, 12, 20));
  EXPECT_EQ(back->rule_n_mcts, spec.rule_n_mcts);
  EXPECT_EQ(back->grid, spec.grid);
  EXPECT_EQ(back->GridArgs(), spec.GridArgs());
  EXPECT_THAT(
      spec.GridArgs(),
      ElementsAre("--n_mcts=1,4", "--seeds=11,12,20", "--planning=fixed,kl",
                  "--rule_n_mcts=kl=8", "--grid=learning_rate=0.01,0.001"));
}

TEST(SweepConfigTest, AxesAreTheOutermostOfTheGridOrder) {
  SweepConfig spec{.n_mcts = {4},
                   .seeds = {1, 2},
                   .grid = {{"batch_size", {"8", "32"}},
                            {"learning_rate", {"0.01", "0.001"}}}};
  std::vector<std::string> names;
  for (const SweepRun& run : spec.Runs()) names.push_back(run.Name());
  // Axes by name, the first slowest, each in its given order.
  EXPECT_THAT(names, ElementsAre("batch_size=8_learning_rate=0.01_n4-s1",
                                 "batch_size=8_learning_rate=0.01_n4-s2",
                                 "batch_size=8_learning_rate=0.001_n4-s1",
                                 "batch_size=8_learning_rate=0.001_n4-s2",
                                 "batch_size=32_learning_rate=0.01_n4-s1",
                                 "batch_size=32_learning_rate=0.01_n4-s2",
                                 "batch_size=32_learning_rate=0.001_n4-s1",
                                 "batch_size=32_learning_rate=0.001_n4-s2"));
  absl::StatusOr<ExperimentConfig> config =
      spec.Runs()[6].ConfigFrom(ExperimentConfig());
  ASSERT_TRUE(config.ok()) << config.status();
  EXPECT_EQ(config->batch_size, 32);
  EXPECT_DOUBLE_EQ(config->learning_rate, 0.001);
  EXPECT_EQ(config->n_mcts, 4);
  EXPECT_EQ(config->seed, 1u);
}

TEST(SweepRunTest, AnAxisValueNeverMakesAPathOrAComma) {
  SweepRun run{.n_mcts = 8,
               .seed = 1,
               .axes = {{"cost_profile", "../profiles/a b,c.json"}}};
  EXPECT_EQ(run.Name(), "cost_profile=..%2Fprofiles%2Fa%20b%2Cc.json_n8-s1");
}

TEST(SweepConfigTest, ARuleMayHaveItsOwnNmctsList) {
  absl::StatusOr<std::map<std::string, std::vector<int>>> lists =
      ParseRuleNmcts({"kl=16,8"}, {"fixed", "paper", "kl"});
  ASSERT_TRUE(lists.ok()) << lists.status();
  SweepConfig spec{.n_mcts = {1, 4},
                   .seeds = {1},
                   .planning = {"fixed", "paper", "kl"},
                   .rule_n_mcts = *lists};
  std::vector<std::string> names;
  for (const SweepRun& run : spec.Runs()) names.push_back(run.Name());
  EXPECT_THAT(names, ElementsAre("n1-s1", "n4-s1", "paper-s1", "kl-n8-s1",
                                 "kl-n16-s1"));
  const std::vector<std::string> planning = {"fixed", "paper", "kl"};
  for (const auto& [texts, error] :
       std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"pcr=8"}, "pcr is not one of --planning=fixed,paper,kl"},
           {{"paper=8"}, "paper sets its own traces"},
           {{"kl=8", "kl=4"}, "--rule_n_mcts names kl twice"},
           {{"kl"}, "--rule_n_mcts must be RULE=n1,n2,..."},
           {{"kl=0"}, "--rule_n_mcts must be a comma-separated list"}}) {
    EXPECT_THAT(ParseRuleNmcts(texts, planning).status().message(),
                HasSubstr(error))
        << texts.front();
  }
}

TEST(ParseGridAxesTest, ValuesAreTheSettingsOwnTexts) {
  absl::StatusOr<std::map<std::string, std::vector<std::string>>> grid =
      ParseGridAxes({"budget=500s,8m20s,1m", "learning_rate=1e-3,0.01"},
                    ExperimentConfig());
  ASSERT_TRUE(grid.ok()) << grid.status();
  EXPECT_THAT(grid->at("budget"), ElementsAre("8m20s", "1m"));
  EXPECT_THAT(grid->at("learning_rate"), ElementsAre("0.001", "0.01"));
  for (const auto& [text, error] :
       std::vector<std::pair<std::string, std::string>>{
           {"n_mcts=1,2", "n_mcts is not a setting a grid can vary"},
           {"seed=1,2", "seed is not a setting a grid can vary"},
           {"no_such=1", "no_such is not a setting a grid can vary"},
           {"learning_rate=fast", "--learning_rate must be"},
           {"learning_rate", "--grid must be SETTING=v1,v2,..."},
           {"learning_rate=", "--grid must be SETTING=v1,v2,..."}}) {
    absl::StatusOr<std::map<std::string, std::vector<std::string>>> parsed =
        ParseGridAxes({text}, ExperimentConfig());
    ASSERT_FALSE(parsed.ok()) << text;
    EXPECT_THAT(parsed.status().message(), HasSubstr(error)) << text;
  }
  EXPECT_THAT(
      ParseGridAxes({"batch_size=8", "batch_size=16"}, ExperimentConfig())
          .status()
          .message(),
      HasSubstr("--grid names batch_size twice"));
}

// The axes' settings are the runs', not the sweep's: their values may
// change between invocations, which settings they are may not.
TEST(CheckSameSettingsTest, AxesMayChangeTheirValuesButNotTheirSettings) {
  ExperimentConfig base;
  const SweepConfig stored = SweepConfigFor(
      base, {.n_mcts = {1}, .grid = {{"learning_rate", {"0.01"}}}});
  EXPECT_FALSE(stored.settings.contains("learning_rate"));
  SweepConfig current = SweepConfigFor(
      base, {.n_mcts = {1}, .grid = {{"learning_rate", {"0.01", "0.1"}}}});
  EXPECT_TRUE(CheckSameSettings(stored, current).ok());
  EXPECT_THAT(CheckSameGrid(stored, current).message(),
              HasSubstr("--grid=learning_rate=0.01 but"));
  current = SweepConfigFor(base, {.n_mcts = {1}});
  EXPECT_THAT(CheckSameSettings(stored, current).message(),
              HasSubstr("grid varies learning_rate but this command's "
                        "varies none"));
}

TEST(FindPresetTest, KnowsThePapersThreeExperimentsAndAcrobot) {
  for (const char* name :
       {"paper-cartpole", "paper-mountaincar", "mountaincar-return-greedy",
        "paper-racecar", "acrobot"}) {
    absl::StatusOr<SweepPreset> preset = FindPreset(name);
    ASSERT_TRUE(preset.ok()) << name;
    EXPECT_GT(preset->budget_seconds, 0);
    EXPECT_GE(preset->seeds, 5);
    EXPECT_EQ(preset->settings.at("budget_kind"), "modeled");
    EXPECT_EQ(preset->settings.at("cost_profile"), "paper2019");
    EXPECT_FALSE(preset->n_mcts.empty());
    EXPECT_TRUE(preset->settings.contains("env"));
  }
  absl::StatusOr<SweepPreset> unknown = FindPreset("paper-pong");
  ASSERT_FALSE(unknown.ok());
  EXPECT_THAT(unknown.status().message(), HasSubstr("paper-cartpole"));
}

}  // namespace
}  // namespace ponder
