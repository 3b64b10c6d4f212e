// `ponder run` survives the death of its parts, end to end with real
// processes: an actor killed with SIGKILL leaves the run going (and is
// restarted if asked); a learner stopped early makes the run fail; a learner
// killed reads as dead; a killed `ponder run` leaves no process behind; and
// --resume refuses what it cannot continue.
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "common/file_util.h"
#include "common/json.h"
#include "experiment/child_process.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "rundir/records.h"
#include "rundir/run_directory.h"
#include "rundir/run_lock.h"
#include "rundir/run_reader.h"
#include "settings/experiment_settings.h"
#include "tests/testing/ponder_process.h"
#include "tests/testing/processes.h"
#include "tests/testing/run_checks.h"

namespace ponder {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

// `ponder run` in dir/run with `flags`, its output in dir/run.log, once
// its budget runs and it has recorded an episode.
absl::StatusOr<ChildProcess> StartRunning(const std::string& dir,
                                          std::vector<std::string> flags) {
  const std::string out = dir + "/run";
  std::vector<std::string> argv = {PONDER_BINARY, "run", "--env=cartpole",
                                   "--n_mcts=2", "--out=" + out};
  argv.insert(argv.end(), flags.begin(), flags.end());
  absl::StatusOr<ChildProcess> run = ChildProcess::Spawn(
      {.argv = argv, .log_path = dir + "/run.log", .name = "ponder run"});
  if (run.ok() && !WaitUntil(*run, [&] { return BudgetRuns(out); })) {
    return absl::DeadlineExceededError(absl::StrCat(
        "the run never got going:\n", TailOfFile(dir + "/run.log", 20)));
  }
  return run;
}

// Sends SIGKILL to actor `name` of the run in `out`; false if none runs.
bool KillActor(const std::string& out, const std::string& name) {
  absl::StatusOr<std::string> endpoint = ReadEndpoint(out);
  if (!endpoint.ok()) return false;
  std::optional<pid_t> actor =
      FindProcess({"actor", "--connect=" + *endpoint, "--actor_name=" + name});
  return actor.has_value() && kill(*actor, SIGKILL) == 0;
}

TEST(RunCrashTest, AKilledActorLeavesTheRunGoing) {
  const std::string dir = FreshDir("crash_actor");
  const std::string out = dir + "/run";
  absl::StatusOr<ChildProcess> run =
      StartRunning(dir, {"--actors=2", "--budget=8s"});
  ASSERT_TRUE(run.ok()) << run.status();
  ASSERT_TRUE(KillActor(out, "actor-1"));
  EXPECT_EQ(run->WaitFor(kPatienceS), 0) << TailOfFile(dir + "/run.log", 30);
  const std::string output = ReadFile(dir + "/run.log").value_or("");
  EXPECT_THAT(output,
              HasSubstr("actor-1 exited with code 137 (killed by signal 9"));
  EXPECT_THAT(output, HasSubstr("logs/actor-1.log"));
  EXPECT_THAT(output, HasSubstr("actor-1 is not restarted"));
  EXPECT_THAT(output, HasSubstr("final performance"));
  EXPECT_TRUE(RunFinished(out));
}

TEST(RunCrashTest, AKilledActorIsRestartedWhenAsked) {
  const std::string dir = FreshDir("crash_restart");
  const std::string out = dir + "/run";
  absl::StatusOr<ChildProcess> run =
      StartRunning(dir, {"--actors=2", "--budget=8s", "--restart_actors=1"});
  ASSERT_TRUE(run.ok()) << run.status();
  ASSERT_TRUE(KillActor(out, "actor-1"));
  // Whatever the learner makes of the newcomer, actor-0 finishes the run.
  EXPECT_EQ(run->WaitFor(kPatienceS), 0) << TailOfFile(dir + "/run.log", 30);
  const std::string output = ReadFile(dir + "/run.log").value_or("");
  EXPECT_THAT(output, HasSubstr("actor-1 exited with code 137"));
  EXPECT_THAT(output, HasSubstr("restarting actor-1 (restart 1 of 1)"));
  // Both actor-1s logged to the slot's log, each from its start.
  const std::string log = ReadFile(out + "/logs/actor-1.log").value_or("");
  EXPECT_EQ(CountOf(log, "connecting to"), 2) << log;
}

TEST(RunCrashTest, ALearnerStoppedEarlyMakesTheRunFail) {
  const std::string dir = FreshDir("crash_learner_term");
  const std::string out = dir + "/run";
  absl::StatusOr<ChildProcess> run = StartRunning(dir, {"--budget=120s"});
  ASSERT_TRUE(run.ok()) << run.status();
  absl::StatusOr<RunProgress> progress = ReadRunProgress(out);
  ASSERT_TRUE(progress.ok());
  ASSERT_EQ(kill(progress->pid, SIGTERM), 0);
  EXPECT_EQ(run->WaitFor(kPatienceS), 1);
  const std::string output = ReadFile(dir + "/run.log").value_or("");
  EXPECT_THAT(output, HasSubstr("the run did not finish"));
  EXPECT_THAT(output, HasSubstr("before the budget was spent"));
  absl::StatusOr<RunSummary> summary = ReadRunSummary(out);
  ASSERT_TRUE(summary.ok()) << summary.status();
  EXPECT_FALSE(summary->finished);
}

TEST(RunCrashTest, AKilledLearnerReadsAsDead) {
  const std::string dir = FreshDir("crash_learner_kill");
  const std::string out = dir + "/run";
  absl::StatusOr<ChildProcess> run = StartRunning(dir, {"--budget=120s"});
  ASSERT_TRUE(run.ok()) << run.status();
  const RunLiveness live = RunLivenessNow(out);
  EXPECT_EQ(live.liveness, Liveness::kLive) << live.reason;
  ASSERT_GT(live.pid, 0);
  ASSERT_EQ(kill(live.pid, SIGKILL), 0);
  EXPECT_EQ(run->WaitFor(kPatienceS), 1);
  EXPECT_THAT(ReadFile(dir + "/run.log").value_or(""),
              HasSubstr("learner exited with code 137"));
  // Its last heartbeat is fresh, but nobody holds its lock.
  const RunLiveness dead = RunLivenessNow(out);
  EXPECT_EQ(dead.liveness, Liveness::kDead);
  EXPECT_THAT(dead.reason, HasSubstr("no learner holds"));
}

TEST(RunCrashTest, AKilledRunLeavesNoProcessBehind) {
  const std::string dir = FreshDir("crash_run_kill");
  const std::string out = dir + "/run";
  absl::StatusOr<ChildProcess> run =
      StartRunning(dir, {"--actors=2", "--budget=120s"});
  ASSERT_TRUE(run.ok()) << run.status();
  const std::vector<pid_t> family = DescendantsOf(run->pid());
  EXPECT_EQ(family.size(), 3u);  // the learner and two actors
  run->Signal(SIGKILL);
  EXPECT_EQ(run->WaitFor(kPatienceS), 128 + SIGKILL);
  EXPECT_TRUE(AllEnd(family));
  // The learner got SIGTERM, not SIGKILL: it wrote its report.
  absl::StatusOr<RunSummary> summary = ReadRunSummary(out);
  ASSERT_TRUE(summary.ok()) << summary.status();
  EXPECT_FALSE(summary->finished);
}

// A run directory as a learner leaves it, without running one: config.json,
// progress.json from `pid` (its heartbeat now), a summary and, finished, a
// final checkpoint.
void FakeRun(const std::string& out, const ExperimentConfig& config,
             proto::RunState state, int64_t pid, bool finished) {
  fs::create_directories(out);
  const RunDirectory run(out);
  Json json = Json::object();
  json["settings"] = SettingsToJson(config);
  ASSERT_TRUE(WriteFileAtomically(run.config(), DumpJson(json)).ok());
  RunProgress progress;
  progress.state = state;
  progress.pid = pid;
  progress.host = ThisHost();
  progress.heartbeat_unix_s =
      absl::ToDoubleSeconds(absl::Now() - absl::UnixEpoch());
  ASSERT_TRUE(
      WriteFileAtomically(run.progress(), DumpJson(ToJson(progress))).ok());
  if (state == proto::RUN_STATE_DONE) {
    RunSummary summary;
    summary.finished = finished;
    ASSERT_TRUE(
        WriteFileAtomically(run.summary(), DumpJson(ToJson(summary))).ok());
    // A finished run has its final checkpoint (without, it resumes).
    if (finished) {
      ASSERT_TRUE(WriteFileAtomically(run.final_checkpoint(), "x").ok());
    }
  }
}

TEST(RunCrashTest, ResumeRefusesWhatItCannotContinue) {
  const std::string dir = FreshDir("resume_refusals");
  ExperimentConfig config;
  config.n_mcts = 4;
  config.schedule = Schedule::kSync;
  const std::pair<std::string, std::string> cases[] = {
      {"absent", "holds no run to continue"},
      {"finished", "has finished"},
      {"live", "is still running"},
      {"conflict", "--n_mcts=9 (the run has 4)"},
  };
  FakeRun(dir + "/finished", config, proto::RUN_STATE_DONE, 1, true);
  // This test stands for a learner that still runs: it holds the lock.
  FakeRun(dir + "/live", config, proto::RUN_STATE_RUNNING, getpid(), false);
  absl::StatusOr<FileLock> live = LockRunDirectory(dir + "/live");
  ASSERT_TRUE(live.ok()) << live.status();
  FakeRun(dir + "/conflict", config, proto::RUN_STATE_DONE, 1, false);
  for (const auto& [name, expected] : cases) {
    const std::string out = dir + "/" + name;
    std::vector<std::string> args = {"run", "--resume", "--out=" + out};
    if (name == "conflict") args.push_back("--n_mcts=9");
    PonderResult result = RunPonder(args, dir);
    EXPECT_EQ(result.exit_code, 2) << name << "\n" << result.output;
    EXPECT_THAT(result.output, HasSubstr(expected)) << name;
    EXPECT_FALSE(fs::exists(out + "/logs")) << name << " started something";
  }
  // Repeating a setting of the run is no conflict (what the learner then
  // makes of this fake run is not this test's business).
  FakeRun(dir + "/agrees", config, proto::RUN_STATE_DONE, 1, false);
  PonderResult agrees = RunPonder(
      {"run", "--resume", "--out=" + dir + "/agrees", "--n_mcts=4"}, dir);
  EXPECT_NE(agrees.exit_code, 2) << agrees.output;
  EXPECT_THAT(agrees.output, Not(HasSubstr("disagree")));
}

TEST(RunCrashTest, ResumeContinuesAStoppedRunToTheEnd) {
  const std::string dir = FreshDir("resume_continue");
  const std::string out = dir + "/run";
  absl::StatusOr<ChildProcess> run =
      StartRunning(dir, {"--budget=6s", "--checkpoint_every=0.5s", "--seed=5"});
  ASSERT_TRUE(run.ok()) << run.status();
  absl::StatusOr<RunProgress> progress = ReadRunProgress(out);
  ASSERT_TRUE(progress.ok());
  ASSERT_EQ(kill(progress->pid, SIGTERM), 0);
  ASSERT_EQ(run->WaitFor(kPatienceS), 1) << TailOfFile(dir + "/run.log", 20);
  absl::StatusOr<RunSummary> stopped = ReadRunSummary(out);
  ASSERT_TRUE(stopped.ok()) << stopped.status();
  ASSERT_FALSE(stopped->finished);

  PonderResult resumed = RunPonder({"run", "--resume", "--out=" + out}, dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_THAT(resumed.output, HasSubstr("resuming run"));
  EXPECT_THAT(resumed.output, HasSubstr("final performance"));
  absl::StatusOr<RunSummary> summary = ReadRunSummary(out);
  ASSERT_TRUE(summary.ok()) << summary.status();
  EXPECT_TRUE(summary->finished);
  EXPECT_GE(summary->episodes, stopped->episodes);
  // Both learners logged to the one log.
  const std::string log = ReadFile(out + "/logs/learner.log").value_or("");
  EXPECT_EQ(CountOf(log, "listening on"), 2) << log;
  // Resuming a finished run is refused.
  PonderResult again = RunPonder({"run", "--resume", "--out=" + out}, dir);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.output, HasSubstr("has finished"));
}

}  // namespace
}  // namespace ponder
