#include "transport/protobuf_log.h"

#include <google/protobuf/stubs/logging.h>

#include <mutex>
#include <string>

#include "absl/strings/str_cat.h"
#include "common/clock.h"
#include "common/log.h"
#include "common/rate_limited_log.h"

namespace ponder {
namespace {

constexpr char kWho[] = "protobuf";

void LimitedHandler(google::protobuf::LogLevel level, const char* filename,
                    int line, const std::string& message) {
  const std::string text = absl::StrCat(filename, ":", line, ": ", message);
  if (level == google::protobuf::LOGLEVEL_FATAL) {
    Log(kWho, text);
    return;
  }
  // Protobuf may log from any thread.
  static std::mutex mutex;
  static RateLimitedLog* const limit = new RateLimitedLog(RealClock::Get());
  std::lock_guard<std::mutex> lock(mutex);
  limit->Record(kWho, text);
}

}  // namespace

void RouteProtobufLogs() { google::protobuf::SetLogHandler(&LimitedHandler); }

}  // namespace ponder
