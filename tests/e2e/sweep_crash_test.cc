// `ponder sweep` owns its directory and takes its runs with it, end to end:
// a second sweep on the same directory is refused, a sweep killed with
// SIGKILL leaves no process of its runs behind, and the next sweep waits
// for a run whose learner is still live before redoing it.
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
#include "sweepdir/sweep_directory.h"
#include "tests/testing/ponder_process.h"
#include "tests/testing/processes.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

// One run, n2-s1.
std::vector<std::string> SweepArgs(const std::string& out,
                                   const std::string& budget) {
  return {PONDER_BINARY, "sweep",    "--env=cartpole",     "--n_mcts=2",
          "--seeds=1",   "--noplot", "--budget=" + budget, "--out=" + out};
}

TEST(SweepCrashTest, OneSweepPerDirectoryAndNoneOfItsProcessesOutlivesIt) {
  const std::string dir = FreshDir("sweep_crash");
  const std::string sweep = dir + "/sweep";
  const std::string run = SweepDirectory(sweep).Run("n2-s1");
  absl::StatusOr<ChildProcess> first =
      ChildProcess::Spawn({.argv = SweepArgs(sweep, "120s"),
                           .log_path = dir + "/first.log",
                           .name = "first sweep"});
  ASSERT_TRUE(first.ok()) << first.status();
  ASSERT_TRUE(WaitUntil(*first, [&] {
    absl::StatusOr<RunProgress> progress = ReadRunProgress(run);
    return progress.ok() && progress->state == proto::RUN_STATE_RUNNING;
  })) << TailOfFile(dir + "/first.log", 20);

  std::vector<std::string> second = SweepArgs(sweep, "120s");
  second.erase(second.begin());
  PonderResult refused = RunPonder(second, dir);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_THAT(refused.output, HasSubstr(absl::StrCat("pid ", first->pid())));
  EXPECT_THAT(refused.output, HasSubstr(SweepDirectory(sweep).lock()));

  // `ponder run`, its learner and its actor.
  const std::vector<pid_t> family = DescendantsOf(first->pid());
  EXPECT_EQ(family.size(), 3u);
  first->Signal(SIGKILL);
  EXPECT_EQ(first->WaitFor(kPatienceS), 128 + SIGKILL);
  EXPECT_TRUE(AllEnd(family));
  // The learner was asked to stop, not killed: it wrote its report.
  absl::StatusOr<RunSummary> summary = ReadRunSummary(run);
  ASSERT_TRUE(summary.ok()) << summary.status();
  EXPECT_FALSE(summary->finished);
}

TEST(SweepCrashTest, TheNextSweepWaitsForARunThatIsStillLive) {
  const std::string dir = FreshDir("sweep_live_run");
  const std::string sweep = dir + "/sweep";
  const std::string run = SweepDirectory(sweep).Run("n2-s1");
  std::vector<std::string> args = SweepArgs(sweep, "1s");
  args.erase(args.begin());
  PonderResult done = RunPonder(args, dir);
  ASSERT_EQ(done.exit_code, 0) << done.output;
  // Make the run unfinished and live: a process that holds its lock, as a
  // learner of a sweep killed a moment ago.
  std::filesystem::remove(RunDirectory(run).summary());
  const std::string lock = RunDirectory(run).lock();
  absl::StatusOr<ChildProcess> stand_in = ChildProcess::Spawn(
      {.argv = {"/bin/sh", "-c",
                "exec 9>>\"$0\" && flock -x 9 && exec sleep 600", lock},
       .log_path = dir + "/stand_in.log",
       .name = "stand-in"});
  ASSERT_TRUE(stand_in.ok()) << stand_in.status();
  ASSERT_TRUE(
      WaitUntil(*stand_in, [&] { return RunLockHolder(run).has_value(); }));
  RunProgress progress;
  progress.state = proto::RUN_STATE_RUNNING;
  progress.pid = stand_in->pid();
  progress.host = ThisHost();
  progress.heartbeat_unix_s =
      absl::ToDoubleSeconds(absl::Now() - absl::UnixEpoch());
  ASSERT_TRUE(WriteFileAtomically(RunDirectory(run).progress(),
                                  DumpJson(ToJson(progress)))
                  .ok());
  absl::StatusOr<ChildProcess> next =
      ChildProcess::Spawn({.argv = SweepArgs(sweep, "1s"),
                           .log_path = dir + "/next.log",
                           .name = "next sweep"});
  ASSERT_TRUE(next.ok()) << next.status();
  EXPECT_TRUE(WaitUntil(*next, [&] {
    return ReadFile(dir + "/next.log")
               .value_or("")
               .find("n2-s1: its run is still live") != std::string::npos;
  })) << TailOfFile(dir + "/next.log", 20);
  // Not touched while its learner lives.
  EXPECT_EQ(ReadRunProgress(run).value_or(RunProgress()).pid, stand_in->pid());
  stand_in->Stop(5.0);
  EXPECT_EQ(next->WaitFor(kPatienceS), 0) << TailOfFile(dir + "/next.log", 20);
  EXPECT_TRUE(RunFinished(run));
}

}  // namespace
}  // namespace ponder
