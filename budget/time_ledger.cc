#include "budget/time_ledger.h"

#include <algorithm>

namespace ponder {

const char* TimeCategoryName(TimeCategory category) {
  switch (category) {
    case TimeCategory::kPlan:
      return "plan";
    case TimeCategory::kAct:
      return "act";
    case TimeCategory::kLearn:
      return "learn";
    case TimeCategory::kMessaging:
      return "messaging";
    case TimeCategory::kWaiting:
      return "waiting";
    case TimeCategory::kOther:
      return "other";
  }
  return "other";
}

double CategorySeconds::Total() const {
  double total = 0.0;
  for (double s : seconds) total += s;
  return total;
}

CategorySeconds& CategorySeconds::operator+=(const CategorySeconds& other) {
  for (int i = 0; i < kNumTimeCategories; ++i) seconds[i] += other.seconds[i];
  return *this;
}

TimeLedger::TimeLedger(Clock* clock) : clock_(clock) { Restart(); }

void TimeLedger::Restart() {
  mark_wall_ = clock_->WallSeconds();
  mark_cpu_ = clock_->CpuSeconds();
  totals_ = LedgerTotals();
}

TimeCategory TimeLedger::Switch(TimeCategory next) {
  ChargeSplit(CategorySeconds());
  TimeCategory previous = current_;
  current_ = next;
  return previous;
}

void TimeLedger::ChargeSplit(const CategorySeconds& known) {
  const double wall = clock_->WallSeconds();
  const double cpu = clock_->CpuSeconds();
  Charge(known, wall - mark_wall_, cpu - mark_cpu_);
  mark_wall_ = wall;
  mark_cpu_ = cpu;
}

void TimeLedger::Charge(const CategorySeconds& known, double wall, double cpu) {
  wall = std::max(wall, 0.0);
  cpu = std::max(cpu, 0.0);
  CategorySeconds shares = known;
  for (double& s : shares.seconds) s = std::max(s, 0.0);
  double known_total = shares.Total();
  if (known_total > wall && known_total > 0.0) {
    for (double& s : shares.seconds) s *= wall / known_total;
    known_total = wall;
  }
  shares[current_] += wall - known_total;
  for (int i = 0; i < kNumTimeCategories; ++i) {
    totals_.wall.seconds[i] += shares.seconds[i];
    totals_.cpu.seconds[i] +=
        wall > 0.0 ? cpu * shares.seconds[i] / wall
                   : (i == static_cast<int>(current_) ? cpu : 0.0);
  }
}

LedgerTotals TimeLedger::Totals() const {
  LedgerTotals totals = totals_;
  totals.wall[current_] += std::max(clock_->WallSeconds() - mark_wall_, 0.0);
  totals.cpu[current_] += std::max(clock_->CpuSeconds() - mark_cpu_, 0.0);
  return totals;
}

}  // namespace ponder
