#include "sweepdir/sweep_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "common/file_util.h"
#include "common/status_macros.h"
#include "sweepdir/sweep_directory.h"

namespace ponder {
namespace {

// An open descriptor of `path` locked with `operation` (LOCK_EX or LOCK_SH)
// without waiting; Unavailable if another process holds a conflicting lock.
absl::StatusOr<int> LockFile(const std::string& path, int operation) {
  const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    return absl::InternalError(
        absl::StrCat("cannot open ", path, ": ", std::strerror(errno)));
  }
  if (flock(fd, operation | LOCK_NB) != 0) {
    const int error = errno;
    close(fd);
    if (error == EWOULDBLOCK) return absl::UnavailableError(path);
    return absl::InternalError(
        absl::StrCat("cannot lock ", path, ": ", std::strerror(error)));
  }
  return fd;
}

// Who holds `path` exclusively: the pid it holds, which the holder writes
// right after locking (it may not have yet).
std::string Holder(const std::string& path) {
  const std::string pid =
      std::string(absl::StripAsciiWhitespace(ReadFile(path).value_or("")));
  return pid.empty() ? "pid unknown" : "pid " + pid;
}

}  // namespace

absl::StatusOr<SweepLock> SweepLock::Acquire(const std::string& dir) {
  const std::string path = SweepDirectory(dir).lock();
  absl::StatusOr<int> fd = LockFile(path, LOCK_EX);
  if (absl::IsUnavailable(fd.status())) {
    // Shared holders are runs of single indexes; they leave the pid alone.
    if (absl::StatusOr<int> shared = LockFile(path, LOCK_SH); shared.ok()) {
      close(*shared);
      return absl::FailedPreconditionError(
          absl::StrCat("`ponder sweep --only_index` processes work in ", dir,
                       " (they hold ", path, " shared); wait for them to end"));
    }
    return absl::FailedPreconditionError(absl::StrCat(
        "another `ponder sweep` works in ", dir, " (", Holder(path), " holds ",
        path, "); wait for it to end or stop it"));
  }
  if (!fd.ok()) return fd.status();
  const std::string pid = absl::StrCat(getpid(), "\n");
  if (ftruncate(*fd, 0) != 0 || pwrite(*fd, pid.data(), pid.size(), 0) !=
                                    static_cast<ssize_t>(pid.size())) {
    const int error = errno;
    close(*fd);
    return absl::InternalError(
        absl::StrCat("cannot write ", path, ": ", std::strerror(error)));
  }
  return SweepLock({*fd});
}

absl::StatusOr<SweepLock> SweepLock::AcquireRun(const std::string& dir,
                                                const std::string& run_name) {
  const SweepDirectory directory(dir);
  const std::string sweep_path = directory.lock();
  absl::StatusOr<int> shared = LockFile(sweep_path, LOCK_SH);
  if (absl::IsUnavailable(shared.status())) {
    return absl::FailedPreconditionError(absl::StrCat(
        "a whole `ponder sweep` works in ", dir, " (", Holder(sweep_path),
        " holds ", sweep_path, "); wait for it to end or stop it"));
  }
  if (!shared.ok()) return shared.status();
  SweepLock lock({*shared});
  const std::string locks = directory.run_locks();
  std::error_code error;
  std::filesystem::create_directories(locks, error);
  if (error) {
    return absl::InternalError(
        absl::StrCat("cannot create ", locks, ": ", error.message()));
  }
  const std::string run_path = directory.RunLock(run_name);
  absl::StatusOr<int> run = LockFile(run_path, LOCK_EX);
  if (absl::IsUnavailable(run.status())) {
    return absl::FailedPreconditionError(absl::StrCat(
        "another process does run ", run_name, " of the sweep in ", dir,
        " (it holds ", run_path, "); wait for it to end or stop it"));
  }
  if (!run.ok()) return run.status();
  lock.fds_.push_back(*run);
  return lock;
}

SweepLock::SweepLock(SweepLock&& other) noexcept
    : fds_(std::exchange(other.fds_, {})) {}

SweepLock& SweepLock::operator=(SweepLock&& other) noexcept {
  if (this != &other) {
    Release();
    fds_ = std::exchange(other.fds_, {});
  }
  return *this;
}

SweepLock::~SweepLock() { Release(); }

void SweepLock::Release() {
  for (int fd : fds_) close(fd);  // releases the lock
  fds_.clear();
}

}  // namespace ponder
