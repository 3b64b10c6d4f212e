// Environments from C plugins through the real binary: `ponder check-env`
// on the example and on a broken plugin, the build line of
// docs/environments.md as an author runs it, `ponder run` and `ponder sweep`
// learning Catch on a modeled budget, and an actor holding another build of
// the plugin refused by its learner, naming --env_file_hash.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/file_util.h"
#include "common/json.h"
#include "experiment/child_process.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/e2e/cluster.h"
#include "tests/testing/ponder_process.h"

namespace ponder {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kCatch = PONDER_EXAMPLES_DIR "/catch.so";

// paper2019 with a section for the plugin at `env_path` that takes every
// cost from its default section (CartPole's in the original), as
// docs/environments.md writes it: no profile prices a plugin unasked.
std::string Paper2019ForPlugin(const std::string& dir,
                               const std::string& env_path) {
  absl::StatusOr<Json> profile =
      ParseJson(ReadFile(PONDER_SOURCE_DIR "/budget/profiles/paper2019.json")
                    .value_or(""));
  EXPECT_TRUE(profile.ok()) << profile.status();
  if (!profile.ok()) return "";
  (*profile)["costs"]["plugin:" + env_path] = Json::object();
  const std::string path = dir + "/catch_paper2019.json";
  EXPECT_TRUE(WriteFileAtomically(path, DumpJson(*profile)).ok());
  return path;
}

// A short modeled Catch run: small enough to learn in a few real seconds,
// the same on every machine.
std::vector<std::string> CatchRunFlags(const std::string& dir,
                                       const std::string& env_path) {
  return {"--env=plugin:" + env_path,
          "--budget=150s",
          "--budget_kind=modeled",
          "--cost_profile=" + Paper2019ForPlugin(dir, env_path),
          "--schedule=sync",
          "--hidden_units=64",
          "--replay_capacity=500",
          "--checkpoint_every=50s"};
}

TEST(PluginCliTest, CheckEnvPassesTheExampleAndNamesABrokenPluginsFault) {
  const std::string dir = FreshDir("plugin_check_env");
  PonderResult good = RunPonder({"check-env", "--env=plugin:" + kCatch}, dir);
  EXPECT_EQ(good.exit_code, 0) << good.output;
  EXPECT_THAT(good.output, HasSubstr("PASS save_restore_exact"));
  EXPECT_THAT(good.output, HasSubstr("6 of 6 checks passed"));
  EXPECT_THAT(good.output, HasSubstr("cost (medians): step "));

  PonderResult broken =
      RunPonder({"check-env", "--env=plugin:" PONDER_TEST_PLUGIN_DIR
                              "/broken_catch_restore.so"},
                dir);
  EXPECT_EQ(broken.exit_code, 1) << broken.output;
  EXPECT_THAT(broken.output, HasSubstr("FAIL save_restore_exact"));

  PonderResult missing =
      RunPonder({"check-env", "--env=plugin:" + dir + "/absent.so"}, dir);
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_THAT(missing.output, HasSubstr("absent.so"));
}

// The compiler line docs/environments.md gives an author outside the tree
// (in a folder holding a checkout named ponder) builds a plugin that passes.
TEST(PluginCliTest, TheDocumentedBuildLineBuildsAPluginThatPasses) {
  absl::StatusOr<std::string> doc =
      ReadFile(PONDER_SOURCE_DIR "/docs/environments.md");
  ASSERT_TRUE(doc.ok()) << doc.status();
  std::string line;
  for (absl::string_view candidate : absl::StrSplit(*doc, '\n')) {
    if (absl::StartsWith(candidate, "cc -std=c99 "))
      line = std::string(candidate);
  }
  ASSERT_FALSE(line.empty()) << "no 'cc -std=c99 ...' line in the doc";
  const std::string dir = FreshDir("plugin_doc_build");
  fs::create_directory_symlink(PONDER_SOURCE_DIR, dir + "/ponder");
  absl::StatusOr<ChildProcess> compiler = ChildProcess::Spawn(
      {.argv = {"/bin/sh", "-c", absl::StrCat("cd '", dir, "' && ", line)},
       .log_path = dir + "/cc.log",
       .name = "cc"});
  ASSERT_TRUE(compiler.ok()) << compiler.status();
  ASSERT_EQ(compiler->WaitFor(120), 0)
      << ReadFile(dir + "/cc.log").value_or("");
  PonderResult check =
      RunPonder({"check-env", "--env=plugin:" + dir + "/catch.so"}, dir);
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

// docs/environments.md's rollout: the ball in the top row's last column, the
// paddle moving right under it; the diagnostics follow.
TEST(PluginCliTest, RolloutStepsAPluginFromAState) {
  const std::string dir = FreshDir("plugin_rollout");
  PonderResult result = RunPonder({"rollout", "--env=plugin:" + kCatch,
                                   "--init_state=0,4,2", "--actions=2,2,2"},
                                  dir);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("\"ball_row\":3.0,\"ball_column\":4.0,"
                                       "\"paddle_column\":4.0"));
}

double FinalPerformance(const std::string& run_dir) {
  absl::StatusOr<Json> summary =
      ParseJson(ReadFile(run_dir + "/summary.json").value_or(""));
  EXPECT_TRUE(summary.ok()) << summary.status();
  if (!summary.ok()) return -2.0;
  EXPECT_EQ(JsonGet<bool>(*summary, "finished").value_or(false), true);
  return JsonGet<double>(*summary, "final_performance").value_or(-2.0);
}

// The mean return of a run's first `count` episodes (episodes.csv's column
// "return").
double FirstEpisodesMean(const std::string& run_dir, int count) {
  const std::vector<std::string> lines =
      absl::StrSplit(ReadFile(run_dir + "/episodes.csv").value_or(""), '\n',
                     absl::SkipEmpty());
  EXPECT_GT(static_cast<int>(lines.size()), count);
  if (static_cast<int>(lines.size()) <= count) return 0.0;
  const std::vector<std::string> header = absl::StrSplit(lines[0], ',');
  const size_t column =
      std::find(header.begin(), header.end(), "return") - header.begin();
  double sum = 0.0;
  for (int i = 1; i <= count; ++i) {
    const std::vector<std::string> fields = absl::StrSplit(lines[i], ',');
    double value = 0.0;
    EXPECT_TRUE(column < fields.size() &&
                absl::SimpleAtod(fields[column], &value))
        << lines[i];
    sum += value;
  }
  return sum / count;
}

// With 8 traces per step the first 50 episodes catch about three balls in
// four (mean return about 0.5); by the end of the budget nearly every one.
TEST(PluginCliTest, RunLearnsCatch) {
  const std::string dir = FreshDir("plugin_run");
  std::vector<std::string> args = {"run", "--n_mcts=8", "--seed=1",
                                   "--out=" + dir + "/run"};
  for (const std::string& flag : CatchRunFlags(dir, kCatch)) {
    args.push_back(flag);
  }
  PonderResult result = RunPonder(args, dir);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const double first = FirstEpisodesMean(dir + "/run", 50);
  const double final_performance = FinalPerformance(dir + "/run");
  EXPECT_GT(final_performance, 0.8);
  EXPECT_GT(final_performance, first + 0.2);
  // The run records the build it ran.
  absl::StatusOr<Json> config =
      ParseJson(ReadFile(dir + "/run/config.json").value_or(""));
  ASSERT_TRUE(config.ok()) << config.status();
  EXPECT_EQ((*config)["settings"]["env_file_hash"].get<std::string>().size(),
            16u);
}

TEST(PluginCliTest, SweepOverAPluginFinishes) {
  const std::string dir = FreshDir("plugin_sweep");
  std::vector<std::string> args = {"sweep", "--n_mcts=2,8", "--seeds=1",
                                   "--noplot", "--out=" + dir + "/sweep"};
  for (const std::string& flag : CatchRunFlags(dir, kCatch)) {
    args.push_back(flag);
  }
  PonderResult result = RunPonder(args, dir);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("| n_mcts"));
  EXPECT_TRUE(fs::exists(dir + "/sweep/results.md"));
}

// `ponder eval` plays a plugin run's network, but not with another build of
// the plugin than the one the run was made with.
TEST(PluginCliTest, EvalRefusesARunWhosePluginWasRebuilt) {
  const std::string dir = FreshDir("plugin_eval");
  const std::string plugin = dir + "/catch.so";
  fs::copy_file(kCatch, plugin, fs::copy_options::overwrite_existing);
  std::vector<std::string> args = {"run", "--n_mcts=2", "--seed=1",
                                   "--out=" + dir + "/run"};
  for (const std::string& flag : CatchRunFlags(dir, plugin)) {
    args.push_back(flag);
  }
  args.push_back("--budget=30s");
  PonderResult run = RunPonder(args, dir);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  PonderResult played =
      RunPonder({"eval", "--run=" + dir + "/run", "--episodes=3"}, dir);
  EXPECT_EQ(played.exit_code, 0) << played.output;
  fs::copy_file(PONDER_TEST_PLUGIN_DIR "/catch_variant.so", plugin,
                fs::copy_options::overwrite_existing);
  PonderResult refused =
      RunPonder({"eval", "--run=" + dir + "/run", "--episodes=3"}, dir);
  EXPECT_EQ(refused.exit_code, 1) << refused.output;
  EXPECT_THAT(refused.output, HasSubstr("env_file_hash"));
}

// The learner holds one build of the plugin; an actor started with the same
// --env path after the file was replaced by another build is refused.
TEST(PluginCliTest, AnActorWithAnotherBuildIsRefused) {
  Cluster cluster("plugin_build");
  const std::string plugin = cluster.run_dir() + "-catch.so";
  fs::copy_file(kCatch, plugin, fs::copy_options::overwrite_existing);
  cluster.StartLearner(
      {"--env=plugin:" + plugin, "--actors=1", "--budget=60s", "--n_mcts=2"});
  // Replaced as a rebuild replaces it: a new file renamed over the old one.
  fs::copy_file(PONDER_TEST_PLUGIN_DIR "/catch_variant.so", plugin + ".new");
  fs::rename(plugin + ".new", plugin);
  const int actor =
      cluster.StartActor({"--env=plugin:" + plugin, "--n_mcts=2"});
  EXPECT_EQ(cluster.WaitActor(actor), 1);
  EXPECT_THAT(cluster.ActorLog(actor), HasSubstr("refused"));
  cluster.learner().Signal(SIGTERM);
  EXPECT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
  // An unauthenticated peer is told only that settings differ; the
  // learner's own log names which.
  EXPECT_THAT(cluster.LearnerLog(), HasSubstr("env_file_hash"));
}

}  // namespace
}  // namespace ponder
