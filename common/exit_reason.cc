#include "common/exit_reason.h"

#include <unistd.h>

#include <cstdlib>

#include "absl/strings/numbers.h"

namespace ponder {

void ReportExitReason(absl::string_view reason) {
  const char* fd_text = std::getenv(kExitReasonFd);
  int fd = -1;
  if (fd_text == nullptr || !absl::SimpleAtoi(fd_text, &fd) || fd < 0) return;
  // One short message into an empty pipe: a single write, or nothing.
  ssize_t ignored = ::write(fd, reason.data(), reason.size());
  (void)ignored;
}

}  // namespace ponder
