// Advisory whole-file locks (flock) that can say who holds them: the one
// learner of a run directory (rundir/run_lock.h) and the sweeps of a sweep
// directory (sweepdir/sweep_lock.h). A lock is held as long as its FileLock
// lives and released by the kernel however the process ends, even by
// SIGKILL; it is not inherited by children (they would hold it after their
// parent died). flock locks belong to the open file, so a second Acquire of
// one path in the same process conflicts with the first, as another
// process's would.
//
//   PONDER_ASSIGN_OR_RETURN(FileLock lock,
//                           FileLock::Acquire(path, LockMode::kExclusive));
//   lock.WriteHolder("pid 4242 on host-a\n").IgnoreError();
//   if (FileLock::HeldExclusively(path)) { ... FileLock::Holder(path) ... }
//
// On a shared volume the locks need a file system whose flock reaches
// across nodes (NFSv4, CephFS).
#ifndef PONDER_COMMON_FILE_LOCK_H_
#define PONDER_COMMON_FILE_LOCK_H_

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace ponder {

enum class LockMode { kShared, kExclusive };

class FileLock {
 public:
  // Locks `path`, creating it (never through a symbolic link), without
  // waiting. Unavailable if another holder's lock conflicts; another error,
  // naming the path and the system's reason, if it cannot be opened.
  static absl::StatusOr<FileLock> Acquire(const std::string& path,
                                          LockMode mode);
  // Whether a process holds `path` exclusively now (a shared probe for an
  // instant; a missing file is held by nobody and is not created).
  static bool HeldExclusively(const std::string& path);
  // What the holder of `path` wrote with WriteHolder, without surrounding
  // white space; "pid unknown" if nothing (yet).
  static std::string Holder(const std::string& path);

  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&& other) noexcept;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  ~FileLock();

  // Replaces the file's text with `holder` (who holds it, for Holder()).
  absl::Status WriteHolder(absl::string_view holder);

 private:
  FileLock(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  void Release();

  int fd_ = -1;
  std::string path_;
};

}  // namespace ponder

#endif  // PONDER_COMMON_FILE_LOCK_H_
