// FileLock: one exclusive holder at a time (even within one process, since
// flock locks belong to the open file), shared holders side by side, the
// holder's note for a refusal, a probe that neither creates nor keeps the
// lock, and a lock file planted as a link is refused.
#include "common/file_lock.h"

#include <unistd.h>

#include <filesystem>
#include <string>

#include "absl/strings/str_cat.h"
#include "common/file_util.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

std::string TempPath(const std::string& name) {
  return absl::StrCat(testing::TempDir(), "/file_lock_", getpid(), "_", name);
}

TEST(FileLockTest, OneExclusiveHolderNamedInItsFile) {
  const std::string path = TempPath("exclusive");
  EXPECT_FALSE(FileLock::HeldExclusively(path));
  EXPECT_FALSE(std::filesystem::exists(path)) << "the probe created it";
  {
    absl::StatusOr<FileLock> lock =
        FileLock::Acquire(path, LockMode::kExclusive);
    ASSERT_TRUE(lock.ok()) << lock.status();
    EXPECT_EQ(FileLock::Holder(path), "pid unknown");
    ASSERT_TRUE(lock->WriteHolder("pid 42 on a-host\n").ok());
    EXPECT_EQ(FileLock::Holder(path), "pid 42 on a-host");
    EXPECT_TRUE(FileLock::HeldExclusively(path));
    EXPECT_TRUE(absl::IsUnavailable(
        FileLock::Acquire(path, LockMode::kExclusive).status()));
    EXPECT_TRUE(absl::IsUnavailable(
        FileLock::Acquire(path, LockMode::kShared).status()));
    // Probing did not take it.
    EXPECT_TRUE(FileLock::HeldExclusively(path));
  }
  EXPECT_FALSE(FileLock::HeldExclusively(path));
  EXPECT_TRUE(FileLock::Acquire(path, LockMode::kExclusive).ok());
}

TEST(FileLockTest, SharedHoldersSideBySideButNotBesideAnExclusiveOne) {
  const std::string path = TempPath("shared");
  absl::StatusOr<FileLock> a = FileLock::Acquire(path, LockMode::kShared);
  absl::StatusOr<FileLock> b = FileLock::Acquire(path, LockMode::kShared);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_FALSE(FileLock::HeldExclusively(path));
  EXPECT_TRUE(absl::IsUnavailable(
      FileLock::Acquire(path, LockMode::kExclusive).status()));
}

TEST(FileLockTest, ALinkAtTheLockIsRefused) {
  const std::string path = TempPath("linked");
  const std::string victim = TempPath("victim");
  ASSERT_TRUE(WriteFileAtomically(victim, "the victim's\n").ok());
  ASSERT_EQ(symlink(victim.c_str(), path.c_str()), 0);
  absl::StatusOr<FileLock> lock = FileLock::Acquire(path, LockMode::kExclusive);
  EXPECT_FALSE(lock.ok());
  EXPECT_EQ(ReadFile(victim).value_or(""), "the victim's\n");
}

}  // namespace
}  // namespace ponder
