// The one learner of a run directory. The learner holds DIR/learner.lock
// exclusively (common/file_lock.h) for its whole life, with "pid N on HOST"
// written in it: no second learner (a resume started while the first still
// runs, however long it has been silent: stopped, swapped out, waiting on a
// stalled disk) writes the same run, and a reader tells a live run from a
// dead one by the lock (rundir/run_reader.h), not by a heartbeat's age.
//
//   PONDER_ASSIGN_OR_RETURN(FileLock lock, LockRunDirectory(dir));
//   if (std::optional<std::string> holder = RunLockHolder(dir)) ...
#ifndef PONDER_RUNDIR_RUN_LOCK_H_
#define PONDER_RUNDIR_RUN_LOCK_H_

#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "common/file_lock.h"

namespace ponder {

// Creates `dir` if needed and locks it for this process; FailedPrecondition
// naming the holder and the lock file if another learner holds it.
absl::StatusOr<FileLock> LockRunDirectory(const std::string& dir);

// Who holds the lock of `dir` ("pid 4242 on host-a"), if anyone does now.
std::optional<std::string> RunLockHolder(const std::string& dir);

}  // namespace ponder

#endif  // PONDER_RUNDIR_RUN_LOCK_H_
