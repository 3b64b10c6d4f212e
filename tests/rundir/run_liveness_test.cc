// RunLivenessOf tells a live run from a dead or finished one: summary.json,
// then the learner's lock (rundir/run_lock.h); progress.json's state and
// heartbeat only inform the reason.
#include <unistd.h>

#include <filesystem>
#include <string>

#include "absl/strings/str_cat.h"
#include "common/file_lock.h"
#include "common/file_util.h"
#include "common/json.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "rundir/records.h"
#include "rundir/run_directory.h"
#include "rundir/run_lock.h"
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

TEST_F(RunLivenessTest, ARunWhoseLockIsHeldIsLiveHoweverOldItsHeartbeat) {
  absl::StatusOr<FileLock> lock = LockRunDirectory(dir_);
  ASSERT_TRUE(lock.ok()) << lock.status();
  // A learner that has locked the run but written no progress yet.
  EXPECT_EQ(LivenessNow(), Liveness::kLive);
  // One stopped (SIGSTOP, a stalled disk) for longer than any heartbeat.
  Write(Beat(100.0));
  const RunLiveness liveness = RunLivenessOf(dir_, kNow);
  EXPECT_EQ(liveness.liveness, Liveness::kLive);
  EXPECT_THAT(liveness.reason,
              HasSubstr(absl::StrCat("pid ", getpid(), " on ", ThisHost(),
                                     " holds ", RunDirectory(dir_).lock())));
  EXPECT_THAT(liveness.reason, HasSubstr("100 s ago"));
  EXPECT_EQ(liveness.pid, getpid());
  ASSERT_TRUE(liveness.progress.has_value());
  EXPECT_EQ(liveness.progress->state, proto::RUN_STATE_RUNNING);
}

TEST_F(RunLivenessTest,
       ARunWhoseLockNobodyHoldsIsDeadHoweverFreshItsHeartbeat) {
  {
    absl::StatusOr<FileLock> lock = LockRunDirectory(dir_);
    ASSERT_TRUE(lock.ok()) << lock.status();
    Write(Beat(0.5));
  }
  const RunLiveness liveness = RunLivenessOf(dir_, kNow);
  EXPECT_EQ(liveness.liveness, Liveness::kDead);
  EXPECT_THAT(liveness.reason, HasSubstr("no learner holds"));
  EXPECT_THAT(liveness.reason, HasSubstr("in state running"));
}

TEST_F(RunLivenessTest, ASecondLearnerIsRefusedNamingTheFirst) {
  absl::StatusOr<FileLock> first = LockRunDirectory(dir_);
  ASSERT_TRUE(first.ok()) << first.status();
  absl::StatusOr<FileLock> second = LockRunDirectory(dir_);
  ASSERT_FALSE(second.ok());
  EXPECT_EQ(second.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(second.status().message(),
              HasSubstr(absl::StrCat("pid ", getpid(), " on ", ThisHost())));
  EXPECT_EQ(RunLockHolder(dir_),
            absl::StrCat("pid ", getpid(), " on ", ThisHost()));
  first = absl::CancelledError("released");  // destroys the lock
  EXPECT_TRUE(LockRunDirectory(dir_).ok());
  EXPECT_FALSE(RunLockHolder(dir_).has_value());
}

TEST_F(RunLivenessTest, ALearnerThatStoppedWithoutFinishingIsDead) {
  for (proto::RunState state :
       {proto::RUN_STATE_DONE, proto::RUN_STATE_FAILED}) {
    RunProgress progress = Beat(0.5);
    progress.state = state;
    Write(progress);
    const RunLiveness liveness = RunLivenessOf(dir_, kNow);
    EXPECT_EQ(liveness.liveness, Liveness::kDead) << RunStateName(state);
    EXPECT_THAT(liveness.reason,
                HasSubstr(absl::StrCat("in state ", RunStateName(state))));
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
