#include "budget/deadline.h"

#include <limits>

namespace ponder {

Deadline Deadline::In(Clock* clock, double seconds) {
  return Deadline(clock, clock->WallSeconds() + seconds);
}

bool Deadline::Passed() const { return Remaining() <= 0.0; }

double Deadline::Remaining() const {
  if (clock_ == nullptr) return std::numeric_limits<double>::infinity();
  return at_ - clock_->WallSeconds();
}

}  // namespace ponder
