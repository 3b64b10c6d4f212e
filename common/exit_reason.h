// A process's last word to the process that started it, through a pipe
// rather than its log: a learner that fails because the disk is full cannot
// write its log, yet `ponder run` can still say why. The parent passes the
// pipe's descriptor in the environment variable kExitReasonFd
// (experiment/child_process.h does, with SpawnOptions::exit_reason); without
// it ReportExitReason does nothing.
//
//   ReportExitReason(status.message());  // just before exiting with an error
#ifndef PONDER_COMMON_EXIT_REASON_H_
#define PONDER_COMMON_EXIT_REASON_H_

#include "absl/strings/string_view.h"

namespace ponder {

inline constexpr char kExitReasonFd[] = "PONDER_EXIT_REASON_FD";

void ReportExitReason(absl::string_view reason);

}  // namespace ponder

#endif  // PONDER_COMMON_EXIT_REASON_H_
