// Logs a message that may repeat without end (a peer flooding bad messages)
// without flooding the log: the first `burst` occurrences in full, then at
// most one line per `interval_s` carrying the latest message and how many
// occurrences were left out since the previous line. One instance per kind
// of message; the clock is injected so tests drive it with a SimulatedClock.
//
//   RateLimitedLog bad_messages(RealClock::Get());
//   bad_messages.Record("learner", absl::StrCat("dropped a bad message: ",
//                                               status.message()));
#ifndef PONDER_COMMON_RATE_LIMITED_LOG_H_
#define PONDER_COMMON_RATE_LIMITED_LOG_H_

#include <cstdint>
#include <optional>
#include <string>

#include "absl/strings/string_view.h"
#include "common/clock.h"

namespace ponder {

struct RateLimitedLogOptions {
  int burst = 5;             // occurrences logged in full, >= 0
  double interval_s = 10.0;  // between the lines after the burst
};

class RateLimitedLog {
 public:
  // `clock` must outlive the log.
  explicit RateLimitedLog(const Clock* clock,
                          const RateLimitedLogOptions& options = {});

  // The line to write for this occurrence of `message`, or nothing when it
  // is left out.
  std::optional<std::string> Admit(absl::string_view message);
  // Admit, then Log(process, line) (common/log.h) if there is a line.
  void Record(absl::string_view process, absl::string_view message);

 private:
  const Clock* clock_;
  RateLimitedLogOptions options_;
  int64_t seen_ = 0;
  int64_t left_out_ = 0;  // since the last line written
  double next_line_ = 0.0;
};

}  // namespace ponder

#endif  // PONDER_COMMON_RATE_LIMITED_LOG_H_
