#include "experiment/sweep_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "common/file_util.h"

namespace ponder {

absl::StatusOr<SweepLock> SweepLock::Acquire(const std::string& dir) {
  const std::string path = absl::StrCat(dir, "/", kSweepLockFile);
  const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    return absl::InternalError(
        absl::StrCat("cannot open ", path, ": ", std::strerror(errno)));
  }
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    close(fd);
    if (error != EWOULDBLOCK) {
      return absl::InternalError(
          absl::StrCat("cannot lock ", path, ": ", std::strerror(error)));
    }
    // The holder writes its pid right after locking; it may not have yet.
    const std::string holder =
        std::string(absl::StripAsciiWhitespace(ReadFile(path).value_or("")));
    return absl::FailedPreconditionError(
        absl::StrCat("another `ponder sweep` works in ", dir, " (",
                     holder.empty() ? "pid unknown" : "pid " + holder,
                     " holds ", path, "); wait for it to end or stop it"));
  }
  const std::string pid = absl::StrCat(getpid(), "\n");
  if (ftruncate(fd, 0) != 0 || pwrite(fd, pid.data(), pid.size(), 0) !=
                                   static_cast<ssize_t>(pid.size())) {
    const int error = errno;
    close(fd);
    return absl::InternalError(
        absl::StrCat("cannot write ", path, ": ", std::strerror(error)));
  }
  return SweepLock(fd);
}

SweepLock::SweepLock(SweepLock&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)) {}

SweepLock& SweepLock::operator=(SweepLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

SweepLock::~SweepLock() {
  if (fd_ >= 0) close(fd_);  // releases the lock
}

}  // namespace ponder
