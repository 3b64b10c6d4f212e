// The locks that keep `ponder sweep` processes from working on the same
// runs: flocks (common/file_lock.h), held as long as the SweepLock lives (the
// process's lifetime in `ponder sweep`) and released by the kernel however
// the process ends, even by SIGKILL.
//
// A whole sweep holds DIR/sweep.lock (SweepDirectory::lock()) exclusively: it
// is the only sweep in DIR. A process doing one run of the grid (`ponder sweep
// --only_index`, one per Kubernetes pod) holds DIR/sweep.lock shared, so any
// number of them work side by side but never beside a whole sweep, and
// DIR/locks/<run>.lock exclusively, so no two do the same run (a retried pod
// whose predecessor still runs). On a shared volume the locks need a file
// system whose flock reaches across nodes (NFSv4, CephFS), as does each run's
// own learner lock (rundir/run_lock.h).
//
//   PONDER_ASSIGN_OR_RETURN(SweepLock lock, SweepLock::Acquire(dir));
//   PONDER_ASSIGN_OR_RETURN(SweepLock one, SweepLock::AcquireRun(dir, name));
//
// Not inherited by children: they would hold it after their parent died.
#ifndef PONDER_SWEEPDIR_SWEEP_LOCK_H_
#define PONDER_SWEEPDIR_SWEEP_LOCK_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/file_lock.h"

namespace ponder {

class SweepLock {
 public:
  // The whole sweep: locks `dir`/sweep.lock (creating it; `dir` must exist)
  // exclusively without waiting and writes this process's pid into it, so a
  // second sweep can say who holds it. FailedPrecondition naming the holder
  // if another process holds it.
  static absl::StatusOr<SweepLock> Acquire(const std::string& dir);
  // One run, `run_name`: `dir`/sweep.lock shared and `dir`/locks/
  // <run_name>.lock exclusively, without waiting. FailedPrecondition naming
  // the whole sweep or the other process doing the run.
  static absl::StatusOr<SweepLock> AcquireRun(const std::string& dir,
                                              const std::string& run_name);

  SweepLock(SweepLock&& other) noexcept = default;
  SweepLock& operator=(SweepLock&& other) noexcept = default;

 private:
  SweepLock() = default;

  std::vector<FileLock> locks_;
};

}  // namespace ponder

#endif  // PONDER_SWEEPDIR_SWEEP_LOCK_H_
