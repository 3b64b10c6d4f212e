// `ponder run` end to end: a learner and an actor over real sockets.
#include <signal.h>

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "common/file_util.h"
#include "common/json.h"
#include "experiment/child_process.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "rundir/run_reader.h"
#include "settings/experiment_settings.h"
#include "tests/testing/ponder_process.h"

namespace ponder {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

TEST(RunCliTest, BadFlagsAreRefusedBeforeAnythingStarts) {
  const std::string dir = FreshDir("run_bad_flags");
  const std::string out = dir + "/run";
  const std::pair<std::vector<std::string>, std::string> cases[] = {
      // The registry's error names the environment rather than the flag.
      {{"--env=pong"}, "environment 'pong'"},
      {{"--n_mcts=0"}, "--n_mcts"},
      {{"--n_mcts=many"}, "--n_mcts"},
      {{"--budget=soon"}, "--budget"},
      {{"--budget_kind=moon"}, "--budget_kind"},
      {{"--schedule=sometimes"}, "--schedule must be sync, async or auto"},
      {{"--time_limit=long"}, "--time_limit must be an integer"},
      {{"--hidden_layers=0"}, "--hidden_layers must be in [1, 1024]"},
      {{"--restart_actors=-1"}, "--restart_actors must be at least 0"},
  };
  for (const auto& [flags, expected] : cases) {
    std::vector<std::string> args = {"run", "--out=" + out};
    args.insert(args.end(), flags.begin(), flags.end());
    PonderResult result = RunPonder(args, dir);
    EXPECT_EQ(result.exit_code, 2) << flags[0] << "\n" << result.output;
    EXPECT_THAT(result.output, HasSubstr(expected)) << flags[0];
    EXPECT_FALSE(fs::exists(out)) << flags[0] << " created the run directory";
  }

  // A run directory that holds something is never overwritten.
  fs::create_directories(out);
  ASSERT_TRUE(WriteFileAtomically(out + "/keep.txt", "mine").ok());
  PonderResult result = RunPonder({"run", "--out=" + out, "--budget=1s"}, dir);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, HasSubstr("--out"));
  EXPECT_EQ(
      std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);
}

TEST(RunCliTest, ARunLeavesEveryFileOfTheRunDirectory) {
  const std::string dir = FreshDir("run_files");
  const std::string out = dir + "/run";
  PonderResult result =
      RunPonder({"run", "--env=cartpole", "--n_mcts=4", "--budget=2s",
                 "--checkpoint_every=0.5s", "--seed=3", "--out=" + out},
                dir);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("final performance"));
  for (const char* file :
       {"config.json", "endpoint", "progress.json", "episodes.csv",
        "learner.csv", "budget.json", "budget_so_far.json", "summary.json",
        "checkpoint.bin", "logs/learner.log", "logs/actor-0.log"}) {
    EXPECT_TRUE(fs::exists(out + "/" + file)) << file;
  }
  EXPECT_FALSE(fs::is_empty(out + "/checkpoints"));
  absl::StatusOr<RunSummary> summary = ReadRunSummary(out);
  ASSERT_TRUE(summary.ok()) << summary.status();
  EXPECT_TRUE(summary->finished);
  EXPECT_EQ(summary->n_mcts, 4);
  EXPECT_EQ(summary->seed, 3u);
  EXPECT_GT(summary->episodes, 0);
  // The progress display read the learner's progress.json.
  EXPECT_THAT(result.output, HasSubstr("episodes"));

  // config.json's settings are the configuration the learner ran, with the
  // schedule, checkpoint interval and updates per sample as in force.
  absl::StatusOr<ExperimentConfig> ran = ReadRunConfig(out);
  ASSERT_TRUE(ran.ok()) << ran.status();
  ExperimentConfig expected;
  expected.n_mcts = 4;
  expected.budget_seconds = 2;
  expected.checkpoint_every_seconds = 0.5;
  expected.seed = 3;
  expected.schedule = Schedule::kSync;
  EXPECT_GT(ran->updates_per_sample, 0);
  expected.updates_per_sample = ran->updates_per_sample;
  EXPECT_EQ(*ran, expected);
}

// Every setting crosses into the learner exactly: ToFlagArgs() of a
// configuration that changes each one (a seed above 2^63, doubles such as
// 0.1 and 1e-5, durations below a second, environment options) comes back
// from config.json unchanged.
TEST(RunCliTest, TheLearnerRunsTheConfigurationItWasGiven) {
  ExperimentConfig config;
  config.env = {"mountaincar", {{"time_limit", "60"}, {"reward", "classic"}}};
  config.seed = (uint64_t{1} << 63) + 1;
  config.n_mcts = 2;
  config.budget_seconds = 0.75;
  config.budget_kind = BudgetKind::kCpu;
  config.cost_profile = "native";  // recorded, unused by a CPU budget
  config.schedule = Schedule::kAsync;
  config.hidden_units = 16;
  config.hidden_layers = 1;
  config.learning_rate = 0.1;
  config.adam_epsilon = 1e-7;
  config.max_global_norm = 0.1 + 0.2;
  config.batch_size = 8;
  config.replay_capacity = 100;
  config.c_start = 1e-5;
  config.c_end = 0.1;
  config.c_decay_steps = 123;
  config.argmax_actions = true;
  config.value_target = ValueTarget::kReturn;
  config.updates_per_sample = 0.5;
  config.publish_every = 3;
  config.max_weights_lag = 2;
  config.checkpoint_every_seconds = 0.25;
  ASSERT_TRUE(config.Validate().ok()) << config.Validate();
  const std::string dir = FreshDir("run_every_setting");
  const std::string out = dir + "/run";
  std::vector<std::string> args = {"run", "--out=" + out};
  for (const std::string& arg : ToFlagArgs(config)) args.push_back(arg);
  PonderResult result = RunPonder(args, dir);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  absl::StatusOr<ExperimentConfig> ran = ReadRunConfig(out);
  ASSERT_TRUE(ran.ok()) << ran.status();
  EXPECT_EQ(ToFlagArgs(*ran), ToFlagArgs(config));
  EXPECT_EQ(*ran, config);
}

// Each learner binds a port the system picks and tells its actors, so runs
// started together cannot take each other's.
TEST(RunCliTest, TwoRunsStartedTogetherBothFinish) {
  const std::string dir = FreshDir("run_together");
  std::vector<ChildProcess> runs;
  for (const char* name : {"a", "b"}) {
    absl::StatusOr<ChildProcess> run = ChildProcess::Spawn(
        {.argv = {PONDER_BINARY, "run", "--env=cartpole", "--n_mcts=2",
                  "--budget=1s", "--out=" + dir + "/" + name},
         .log_path = dir + "/" + name + ".log",
         .name = name});
    ASSERT_TRUE(run.ok()) << run.status();
    runs.push_back(*std::move(run));
  }
  for (ChildProcess& run : runs) {
    EXPECT_EQ(run.WaitFor(120.0), 0) << TailOfFile(run.log_path(), 20);
  }
  std::set<std::string> endpoints;
  for (const char* name : {"a", "b"}) {
    const std::string out = dir + "/" + name;
    absl::StatusOr<RunSummary> summary = ReadRunSummary(out);
    ASSERT_TRUE(summary.ok()) << summary.status();
    EXPECT_TRUE(summary->finished) << name;
    absl::StatusOr<std::string> endpoint = ReadFile(out + "/endpoint");
    ASSERT_TRUE(endpoint.ok()) << endpoint.status();
    EXPECT_THAT(*endpoint, StartsWith("tcp://127.0.0.1:"));
    endpoints.insert(*endpoint);
  }
  EXPECT_EQ(endpoints.size(), 2u);
}

TEST(RunCliTest, InterruptKeepsWhatWasRecorded) {
  const std::string dir = FreshDir("run_interrupt");
  const std::string out = dir + "/run";
  absl::StatusOr<ChildProcess> run = ChildProcess::Spawn(
      {.argv = {PONDER_BINARY, "run", "--env=cartpole", "--n_mcts=2",
                "--budget=120s", "--out=" + out},
       .log_path = dir + "/run.log",
       .name = "ponder run"});
  ASSERT_TRUE(run.ok()) << run.status();
  // Interrupt once an episode has been recorded.
  while (!run->Poll().has_value()) {
    absl::StatusOr<std::string> episodes = ReadFile(out + "/episodes.csv");
    if (episodes.ok() &&
        std::count(episodes->begin(), episodes->end(), '\n') >= 2) {
      break;
    }
    run->WaitFor(0.05);
  }
  run->Signal(SIGINT);
  EXPECT_EQ(run->WaitFor(120.0), 130) << TailOfFile(dir + "/run.log", 20);
  EXPECT_TRUE(fs::exists(out + "/episodes.csv"));
  absl::StatusOr<RunSummary> summary = ReadRunSummary(out);
  ASSERT_TRUE(summary.ok()) << summary.status();
  EXPECT_GT(summary->episodes, 0);
  // What makes a sweep redo an interrupted run.
  EXPECT_FALSE(summary->finished);
}

}  // namespace
}  // namespace ponder
