#include "rundir/run_lock.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <system_error>
#include <thread>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "rundir/records.h"
#include "rundir/run_directory.h"

namespace ponder {
namespace {

// A reader's probe (RunLockHolder) holds the lock shared for an instant: a
// learner starting just then tries again for this long before it gives up.
constexpr int kAttempts = 50;
constexpr auto kBetweenAttempts = std::chrono::milliseconds(10);

}  // namespace

absl::StatusOr<FileLock> LockRunDirectory(const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    return absl::UnavailableError(absl::StrCat(
        "cannot create the run directory --out=", dir, ": ", error.message()));
  }
  const std::string path = RunDirectory(dir).lock();
  absl::StatusOr<FileLock> lock = FileLock::Acquire(path, LockMode::kExclusive);
  for (int attempt = 1;
       attempt < kAttempts && absl::IsUnavailable(lock.status()) &&
       !FileLock::HeldExclusively(path);
       ++attempt) {
    std::this_thread::sleep_for(kBetweenAttempts);
    lock = FileLock::Acquire(path, LockMode::kExclusive);
  }
  if (absl::IsUnavailable(lock.status())) {
    return absl::FailedPreconditionError(absl::StrCat(
        "another learner works on the run in ", dir, " (",
        FileLock::Holder(path), " holds ", path,
        "); two learners would mix their records: stop it or wait for it "
        "to end"));
  }
  if (!lock.ok()) return lock.status();
  // Only for a refusal to name; a full disk must not stop the run here.
  lock->WriteHolder(absl::StrCat("pid ", getpid(), " on ", ThisHost(), "\n"))
      .IgnoreError();
  return lock;
}

std::optional<std::string> RunLockHolder(const std::string& dir) {
  const std::string path = RunDirectory(dir).lock();
  if (!FileLock::HeldExclusively(path)) return std::nullopt;
  return FileLock::Holder(path);
}

}  // namespace ponder
