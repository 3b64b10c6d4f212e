// `ponder run` end to end: a learner and an actor over real sockets.
#include <signal.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "common/file_util.h"
#include "common/json.h"
#include "experiment/child_process.h"
#include "rundir/run_reader.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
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
        "learner.csv", "budget.json", "summary.json", "checkpoint.bin",
        "logs/learner.log", "logs/actor-0.log"}) {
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
