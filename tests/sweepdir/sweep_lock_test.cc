// One whole-sweep SweepLock per sweep directory at a time, or any number of
// one-run locks of different runs; released when destroyed, and never held
// by a child the holder started.
#include "sweepdir/sweep_lock.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "absl/strings/str_cat.h"
#include "common/file_util.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "sweepdir/sweep_directory.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

std::string FreshDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/sweep_lock_test/" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(SweepLockTest, ASecondLockIsRefusedNamingTheHolder) {
  const std::string dir = FreshDir("second");
  absl::StatusOr<SweepLock> first = SweepLock::Acquire(dir);
  ASSERT_TRUE(first.ok()) << first.status();
  EXPECT_EQ(ReadFile(SweepDirectory(dir).lock()).value_or(""),
            absl::StrCat("pid ", getpid(), "\n"));
  // flock locks belong to the open file, so even this process is refused.
  absl::StatusOr<SweepLock> second = SweepLock::Acquire(dir);
  ASSERT_FALSE(second.ok());
  EXPECT_EQ(second.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(second.status().message(),
              HasSubstr(absl::StrCat("pid ", getpid())));
  EXPECT_THAT(second.status().message(), HasSubstr(dir));
}

TEST(SweepLockTest, ReleasedWhenDestroyedEvenWhileItsChildrenRun) {
  const std::string dir = FreshDir("released");
  pid_t child = 0;
  {
    absl::StatusOr<SweepLock> lock = SweepLock::Acquire(dir);
    ASSERT_TRUE(lock.ok()) << lock.status();
    char sleep[] = "/bin/sleep";
    char seconds[] = "100";
    char* argv[] = {sleep, seconds, nullptr};
    ASSERT_EQ(posix_spawn(&child, sleep, nullptr, nullptr, argv, environ), 0);
  }
  absl::StatusOr<SweepLock> again = SweepLock::Acquire(dir);
  EXPECT_TRUE(again.ok()) << again.status();
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
}

TEST(SweepLockTest, RunsOfOneSweepShareItButNotARunOrAWholeSweep) {
  const std::string dir = FreshDir("runs");
  absl::StatusOr<SweepLock> first = SweepLock::AcquireRun(dir, "n8-s1");
  ASSERT_TRUE(first.ok()) << first.status();
  absl::StatusOr<SweepLock> other = SweepLock::AcquireRun(dir, "n8-s2");
  EXPECT_TRUE(other.ok()) << other.status();
  absl::StatusOr<SweepLock> same = SweepLock::AcquireRun(dir, "n8-s1");
  ASSERT_FALSE(same.ok());
  EXPECT_EQ(same.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(same.status().message(), HasSubstr("n8-s1"));
  absl::StatusOr<SweepLock> whole = SweepLock::Acquire(dir);
  ASSERT_FALSE(whole.ok());
  EXPECT_THAT(whole.status().message(), HasSubstr("--only_index"));

  // Once the runs are done the whole sweep may start, and then keeps runs
  // out, naming itself.
  *first = std::move(*other);  // releases n8-s1's lock
  other = absl::UnknownError("moved");
  first = absl::UnknownError("released");
  absl::StatusOr<SweepLock> after = SweepLock::Acquire(dir);
  ASSERT_TRUE(after.ok()) << after.status();
  absl::StatusOr<SweepLock> run = SweepLock::AcquireRun(dir, "n8-s1");
  ASSERT_FALSE(run.ok());
  EXPECT_THAT(run.status().message(),
              HasSubstr(absl::StrCat("pid ", getpid())));
}

TEST(SweepLockTest, AMissingDirectoryIsAnErrorNamingIt) {
  absl::StatusOr<SweepLock> lock = SweepLock::Acquire("/nonexistent/sweep");
  ASSERT_FALSE(lock.ok());
  EXPECT_THAT(lock.status().message(), HasSubstr("/nonexistent/sweep"));
}

}  // namespace
}  // namespace ponder
