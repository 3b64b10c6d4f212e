// sweep.json, the sweep directory's record of what the sweep is
// (sweep_records.h: SweepConfig): written by `ponder sweep` when it first
// works in a directory, read by every later invocation, --aggregate and
// `ponder plot`.
//
//   absl::StatusOr<SweepConfig> stored = ReadSweepConfig(dir);
//   if (absl::IsNotFound(stored.status())) ...  // not a sweep yet
//   PONDER_RETURN_IF_ERROR(WriteSweepConfig(dir, spec));
#ifndef PONDER_SWEEPDIR_SWEEP_CONFIG_FILE_H_
#define PONDER_SWEEPDIR_SWEEP_CONFIG_FILE_H_

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "sweepdir/sweep_records.h"

namespace ponder {

// `sweep_dir`/sweep.json: NotFound if there is none (not a sweep yet),
// InvalidArgument naming the file if it does not parse.
absl::StatusOr<SweepConfig> ReadSweepConfig(const std::string& sweep_dir);
absl::Status WriteSweepConfig(const std::string& sweep_dir,
                            const SweepConfig& spec);
// Writes sweep.json only if there is none, atomically even against other
// processes doing the same on a shared volume (a hard link, which fails if
// the name exists): true if this call wrote it.
absl::StatusOr<bool> WriteSweepConfigIfAbsent(const std::string& sweep_dir,
                                            const SweepConfig& spec);

}  // namespace ponder

#endif  // PONDER_SWEEPDIR_SWEEP_CONFIG_FILE_H_
