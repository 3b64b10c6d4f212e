#include "common/rate_limited_log.h"

#include "absl/strings/str_cat.h"
#include "common/log.h"

namespace ponder {

RateLimitedLog::RateLimitedLog(const Clock* clock,
                               const RateLimitedLogOptions& options)
    : clock_(clock), options_(options) {}

std::optional<std::string> RateLimitedLog::Admit(absl::string_view message) {
  const double now = clock_->WallSeconds();
  if (++seen_ <= options_.burst) {
    next_line_ = now + options_.interval_s;
    return std::string(message);
  }
  if (now < next_line_) {
    ++left_out_;
    return std::nullopt;
  }
  std::string line =
      left_out_ == 0
          ? std::string(message)
          : absl::StrCat(message, " (", left_out_,
                         " more like it left out of the log since the last)");
  left_out_ = 0;
  next_line_ = now + options_.interval_s;
  return line;
}

void RateLimitedLog::Record(absl::string_view process,
                            absl::string_view message) {
  if (std::optional<std::string> line = Admit(message)) Log(process, *line);
}

}  // namespace ponder
