#include "experiment/status_line.h"

#include "common/clock.h"

namespace ponder {

void StatusLine::Show(const std::string& line, bool force) {
  if (out_ == nullptr) return;
  if (rewrite_) {
    std::fprintf(out_, "\r%s\x1b[K", line.c_str());
    line_open_ = true;
  } else if (force || MonotonicSeconds() - last_plain_ >= plain_every_s_) {
    std::fprintf(out_, "%s\n", line.c_str());
    last_plain_ = MonotonicSeconds();
  }
  std::fflush(out_);
}

void StatusLine::Say(const std::string& message) {
  if (out_ == nullptr) return;
  Close();
  std::fprintf(out_, "%s\n", message.c_str());
  std::fflush(out_);
}

void StatusLine::Close() {
  if (line_open_ && out_ != nullptr) std::fputc('\n', out_);
  line_open_ = false;
}

}  // namespace ponder
