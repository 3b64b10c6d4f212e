// One-line log messages to stderr for the learner, actor and probe
// processes (in containers stderr is the log; `ponder run` redirects it to
// logs/<process>.log). A line is always one line: control characters in a
// message (a peer's name may hold newlines or terminal escapes) are shown
// as \xNN, so that nobody can forge a line or drive the reader's terminal.
//
//   Log("learner", absl::StrCat("listening on ", endpoint));
//   // 2026-12-13T14:55:01.123Z learner: listening on tcp://0.0.0.0:5555
#ifndef PONDER_COMMON_LOG_H_
#define PONDER_COMMON_LOG_H_

#include <string>

#include "absl/strings/string_view.h"

namespace ponder {

void Log(absl::string_view process, absl::string_view message);

// `text` with its control characters (C0, DEL, and C1 in UTF-8) as \xNN.
std::string LogSafe(absl::string_view text);

}  // namespace ponder

#endif  // PONDER_COMMON_LOG_H_
