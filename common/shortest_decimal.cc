#include "common/shortest_decimal.h"

#include <charconv>
#include <cmath>
#include <cstdint>

#include "absl/strings/str_cat.h"

namespace ponder {

std::string ShortestDecimal(double value) {
  if (!std::isfinite(value)) return "null";
  // Every whole number up to 2^53 is exact, so its integer text round-trips;
  // to_chars would pick an exponent where that is shorter. -0.0 is whole
  // too, but its integer text would lose the sign.
  constexpr double kMaxExactInteger = 9007199254740992.0;
  const bool negative_zero = value == 0.0 && std::signbit(value);
  if (!negative_zero && std::fabs(value) <= kMaxExactInteger &&
      value == std::trunc(value)) {
    return absl::StrCat(static_cast<int64_t>(value));
  }
  char buffer[32];
  const std::to_chars_result result =
      std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

}  // namespace ponder
