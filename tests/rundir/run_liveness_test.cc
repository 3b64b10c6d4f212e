// RunLivenessOf tells a live run from a dead or finished one by what the
// run directory holds: summary.json, progress.json's state and heartbeat.
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "common/file_util.h"
#include "common/json.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "rundir/records.h"
#include "rundir/run_directory.h"
#include "rundir/run_reader.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

constexpr double kNow = 1797000000.0;

class RunLivenessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "/run_liveness";
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }

  // A heartbeat from this process, `age_s` before kNow.
  RunProgress Beat(double age_s) const {
    RunProgress progress;
    progress.state = proto::RUN_STATE_RUNNING;
    progress.heartbeat_unix_s = kNow - age_s;
    progress.pid = getpid();
    progress.host = ThisHost();
    return progress;
  }

  void Write(const RunProgress& progress) const {
    ASSERT_TRUE(WriteFileAtomically(RunDirectory(dir_).progress(),
                                    DumpJson(ToJson(progress)))
                    .ok());
  }

  Liveness LivenessNow() const { return RunLivenessOf(dir_, kNow).liveness; }

  std::string dir_;
};

TEST_F(RunLivenessTest, NothingWrittenIsNotStarted) {
  EXPECT_EQ(LivenessNow(), Liveness::kNotStarted);
}

TEST_F(RunLivenessTest, AFreshHeartbeatFromARunningLearnerIsLive) {
  Write(Beat(1.0));
  const RunLiveness liveness = RunLivenessOf(dir_, kNow);
  EXPECT_EQ(liveness.liveness, Liveness::kLive);
  EXPECT_EQ(liveness.pid, getpid());
  ASSERT_TRUE(liveness.progress.has_value());
  EXPECT_EQ(liveness.progress->state, proto::RUN_STATE_RUNNING);
}

TEST_F(RunLivenessTest, AStaleHeartbeatIsDeadWhereverItRan) {
  RunProgress progress = Beat(kStaleHeartbeatS + 1.0);
  progress.host = "another-host";
  Write(progress);
  const RunLiveness liveness = RunLivenessOf(dir_, kNow);
  EXPECT_EQ(liveness.liveness, Liveness::kDead);
  EXPECT_THAT(liveness.reason, HasSubstr("no heartbeat"));
}

TEST_F(RunLivenessTest, AFreshHeartbeatOfAPidThatEndedHereIsDead) {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  ASSERT_GT(child, 0);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  RunProgress progress = Beat(0.5);
  progress.pid = child;
  Write(progress);
  const RunLiveness liveness = RunLivenessOf(dir_, kNow);
  EXPECT_EQ(liveness.liveness, Liveness::kDead);
  EXPECT_THAT(liveness.reason, HasSubstr("no longer running"));
  // On another host that pid says nothing: the heartbeat decides.
  progress.host = "another-host";
  Write(progress);
  EXPECT_EQ(LivenessNow(), Liveness::kLive);
}

TEST_F(RunLivenessTest, AZombieLearnerIsDead) {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  ASSERT_GT(child, 0);
  // Not reaped yet: wait for it to end without reaping it.
  siginfo_t info = {};
  ASSERT_EQ(waitid(P_PID, child, &info, WEXITED | WNOWAIT), 0);
  RunProgress progress = Beat(0.5);
  progress.pid = child;
  Write(progress);
  EXPECT_EQ(LivenessNow(), Liveness::kDead);
  int status = 0;
  waitpid(child, &status, 0);
}

TEST_F(RunLivenessTest, ALearnerThatStoppedWithoutFinishingIsDead) {
  for (proto::RunState state :
       {proto::RUN_STATE_DONE, proto::RUN_STATE_FAILED}) {
    RunProgress progress = Beat(0.5);
    progress.state = state;
    Write(progress);
    const RunLiveness liveness = RunLivenessOf(dir_, kNow);
    EXPECT_EQ(liveness.liveness, Liveness::kDead) << RunStateName(state);
    EXPECT_THAT(liveness.reason, HasSubstr("without finishing"));
  }
}

TEST_F(RunLivenessTest, AFinishedSummaryIsFinished) {
  RunProgress progress = Beat(100.0);
  progress.state = proto::RUN_STATE_DONE;
  Write(progress);
  RunSummary summary;
  summary.finished = true;
  ASSERT_TRUE(WriteFileAtomically(RunDirectory(dir_).summary(),
                                  DumpJson(ToJson(summary)))
                  .ok());
  EXPECT_EQ(LivenessNow(), Liveness::kFinished);
}

}  // namespace
}  // namespace ponder
