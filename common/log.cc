#include "common/log.h"

#include <cstdio>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"

namespace ponder {

std::string LogSafe(absl::string_view text) {
  std::string safe;
  safe.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    // C1 controls (U+0080 to U+009F) in UTF-8: 0xC2 0x80 to 0xC2 0x9F.
    const bool c1 = c == 0xC2 && i + 1 < text.size() &&
                    (static_cast<unsigned char>(text[i + 1]) & 0xE0) == 0x80;
    if (c < 0x20 || c == 0x7F || c1) {
      const unsigned char shown =
          c1 ? static_cast<unsigned char>(text[++i]) : c;
      absl::StrAppend(&safe, "\\x", absl::Hex(shown, absl::kZeroPad2));
    } else {
      safe.push_back(text[i]);
    }
  }
  return safe;
}

void Log(absl::string_view process, absl::string_view message) {
  const std::string line =
      absl::StrCat(absl::FormatTime("%Y-%m-%dT%H:%M:%E3SZ", absl::Now(),
                                    absl::UTCTimeZone()),
                   " ", LogSafe(process), ": ", LogSafe(message), "\n");
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
}

}  // namespace ponder
