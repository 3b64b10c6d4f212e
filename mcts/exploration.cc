#include "mcts/exploration.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"

namespace ponder {

double ExplorationSchedule::At(int64_t total_real_steps) const {
  if (decay_steps <= 0 || total_real_steps >= decay_steps) return end;
  const double fraction =
      static_cast<double>(std::max<int64_t>(total_real_steps, 0)) /
      static_cast<double>(decay_steps);
  return start + (end - start) * fraction;
}

absl::Status ExplorationSchedule::Validate() const {
  if (!std::isfinite(start) || !std::isfinite(end) || start < 0 || end < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("exploration schedule: start and end must be finite and "
                     "non-negative, got start=",
                     start, " end=", end));
  }
  return absl::OkStatus();
}

}  // namespace ponder
