// The lock that makes `ponder sweep` the only one working in its directory:
// an flock on DIR/sweep.lock, held as long as the SweepLock lives (the
// process's lifetime in `ponder sweep`) and released by the kernel however
// the process ends, even by SIGKILL. The file holds the holder's pid, so a
// second sweep can say who holds it.
//
//   PONDER_ASSIGN_OR_RETURN(SweepLock lock, SweepLock::Acquire(dir));
//   ... run the sweep ...
//
// Not inherited by children: they would hold it after their parent died.
#ifndef PONDER_EXPERIMENT_SWEEP_LOCK_H_
#define PONDER_EXPERIMENT_SWEEP_LOCK_H_

#include <string>

#include "absl/status/statusor.h"

namespace ponder {

class SweepLock {
 public:
  // Locks `dir`/sweep.lock (creating it; `dir` must exist) without waiting.
  // FailedPrecondition naming the holder's pid if another process holds it.
  static absl::StatusOr<SweepLock> Acquire(const std::string& dir);

  SweepLock(SweepLock&& other) noexcept;
  SweepLock& operator=(SweepLock&& other) noexcept;
  SweepLock(const SweepLock&) = delete;
  SweepLock& operator=(const SweepLock&) = delete;
  ~SweepLock();

 private:
  explicit SweepLock(int fd) : fd_(fd) {}

  int fd_ = -1;
};

// The lock file's name inside a sweep directory.
inline constexpr char kSweepLockFile[] = "sweep.lock";

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_SWEEP_LOCK_H_
