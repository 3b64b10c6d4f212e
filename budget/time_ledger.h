// Where a process's time went: plan, act, learn, messaging, waiting, other,
// in wall and CPU seconds.
//
// The ledger is always in exactly one category; Switch() charges the time
// since the last switch to the current category and moves on, so the
// categories sum to the elapsed time by construction:
//
//   TimeLedger ledger(RealClock::Get());    // starts in kOther
//   ledger.Switch(TimeCategory::kWaiting);  // blocked on a socket...
//   ledger.Switch(TimeCategory::kLearn);    // ...then training
//   LedgerTotals totals = ledger.Totals();  // totals.wall.Total() == elapsed
//
// Work whose parts are timed elsewhere (an episode's plan and act seconds)
// is charged with ChargeSplit(). Not thread-safe.
#ifndef PONDER_BUDGET_TIME_LEDGER_H_
#define PONDER_BUDGET_TIME_LEDGER_H_

#include <array>
#include <string_view>

#include "common/clock.h"

namespace ponder {

enum class TimeCategory { kPlan, kAct, kLearn, kMessaging, kWaiting, kOther };
inline constexpr int kNumTimeCategories = 6;

// "plan", "act", "learn", "messaging", "waiting", "other".
const char* TimeCategoryName(TimeCategory category);

// Seconds per category.
struct CategorySeconds {
  std::array<double, kNumTimeCategories> seconds{};

  double& operator[](TimeCategory c) { return seconds[static_cast<int>(c)]; }
  double operator[](TimeCategory c) const {
    return seconds[static_cast<int>(c)];
  }
  double Total() const;
  CategorySeconds& operator+=(const CategorySeconds& other);
};

struct LedgerTotals {
  CategorySeconds wall;
  CategorySeconds cpu;
};

class TimeLedger {
 public:
  // Starts now, in kOther.
  explicit TimeLedger(Clock* clock);

  // Forgets everything charged so far and starts again now (the budget
  // starts after connecting, and only budget time is accounted).
  void Restart();

  // Charges the time since the last mark to the current category, then
  // makes `next` current. Returns the previous category.
  TimeCategory Switch(TimeCategory next);
  TimeCategory current() const { return current_; }

  // Charges the interval since the last mark as `known` wall seconds per
  // category (scaled down if they exceed the interval), the rest of the
  // interval to the current category. CPU seconds are split in the same
  // proportions as wall seconds.
  void ChargeSplit(const CategorySeconds& known);

  // Everything charged so far, plus the running interval charged to the
  // current category.
  LedgerTotals Totals() const;

 private:
  void Charge(const CategorySeconds& wall_shares, double wall, double cpu);

  Clock* clock_;
  TimeCategory current_ = TimeCategory::kOther;
  double mark_wall_ = 0.0;
  double mark_cpu_ = 0.0;
  LedgerTotals totals_;
};

// Makes `category` current for a scope and restores the previous one after.
class LedgerScope {
 public:
  LedgerScope(TimeLedger* ledger, TimeCategory category)
      : ledger_(ledger), previous_(ledger->Switch(category)) {}
  ~LedgerScope() { ledger_->Switch(previous_); }
  LedgerScope(const LedgerScope&) = delete;
  LedgerScope& operator=(const LedgerScope&) = delete;

 private:
  TimeLedger* ledger_;
  TimeCategory previous_;
};

}  // namespace ponder

#endif  // PONDER_BUDGET_TIME_LEDGER_H_
