// A point in time on one process's monotonic wall clock: where an actor's
// share of a wall budget ends (budget/budget_meter.h).
//
//   Deadline deadline = Deadline::In(clock, 5.0);
//   while (!deadline.Passed()) { ... }
#ifndef PONDER_BUDGET_DEADLINE_H_
#define PONDER_BUDGET_DEADLINE_H_

#include "common/clock.h"

namespace ponder {

class Deadline {
 public:
  // A deadline that never passes.
  Deadline() = default;
  // `seconds` from now on `clock` (which must outlive the deadline).
  static Deadline In(Clock* clock, double seconds);

  bool Passed() const;
  // Seconds left (negative once passed; +inf for a deadline that never
  // passes).
  double Remaining() const;

 private:
  Deadline(Clock* clock, double at) : clock_(clock), at_(at) {}
  Clock* clock_ = nullptr;
  double at_ = 0.0;
};

}  // namespace ponder

#endif  // PONDER_BUDGET_DEADLINE_H_
