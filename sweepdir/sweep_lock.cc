#include "sweepdir/sweep_lock.h"

#include <unistd.h>

#include <filesystem>
#include <system_error>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "sweepdir/sweep_directory.h"

namespace ponder {

absl::StatusOr<SweepLock> SweepLock::Acquire(const std::string& dir) {
  const std::string path = SweepDirectory(dir).lock();
  absl::StatusOr<FileLock> lock = FileLock::Acquire(path, LockMode::kExclusive);
  if (absl::IsUnavailable(lock.status())) {
    // Shared holders are runs of single indexes; they leave the pid alone.
    if (!FileLock::HeldExclusively(path)) {
      return absl::FailedPreconditionError(
          absl::StrCat("`ponder sweep --only_index` processes work in ", dir,
                       " (they hold ", path, " shared); wait for them to end"));
    }
    return absl::FailedPreconditionError(absl::StrCat(
        "another `ponder sweep` works in ", dir, " (", FileLock::Holder(path),
        " holds ", path, "); wait for it to end or stop it"));
  }
  if (!lock.ok()) return lock.status();
  PONDER_RETURN_IF_ERROR(
      lock->WriteHolder(absl::StrCat("pid ", getpid(), "\n")));
  SweepLock whole;
  whole.locks_.push_back(*std::move(lock));
  return whole;
}

absl::StatusOr<SweepLock> SweepLock::AcquireRun(const std::string& dir,
                                                const std::string& run_name) {
  const SweepDirectory directory(dir);
  const std::string sweep_path = directory.lock();
  absl::StatusOr<FileLock> shared =
      FileLock::Acquire(sweep_path, LockMode::kShared);
  if (absl::IsUnavailable(shared.status())) {
    return absl::FailedPreconditionError(
        absl::StrCat("a whole `ponder sweep` works in ", dir, " (",
                     FileLock::Holder(sweep_path), " holds ", sweep_path,
                     "); wait for it to end or stop it"));
  }
  if (!shared.ok()) return shared.status();
  SweepLock lock;
  lock.locks_.push_back(*std::move(shared));
  const std::string locks = directory.run_locks();
  std::error_code error;
  std::filesystem::create_directories(locks, error);
  if (error) {
    return absl::InternalError(
        absl::StrCat("cannot create ", locks, ": ", error.message()));
  }
  const std::string run_path = directory.RunLock(run_name);
  absl::StatusOr<FileLock> run =
      FileLock::Acquire(run_path, LockMode::kExclusive);
  if (absl::IsUnavailable(run.status())) {
    return absl::FailedPreconditionError(absl::StrCat(
        "another process does run ", run_name, " of the sweep in ", dir,
        " (it holds ", run_path, "); wait for it to end or stop it"));
  }
  if (!run.ok()) return run.status();
  lock.locks_.push_back(*std::move(run));
  return lock;
}

}  // namespace ponder
