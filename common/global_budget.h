// The run's global time budget and the deadlines derived from it.
//
// The learner keeps one GlobalBudget: it starts when every expected actor
// holds the first weights and counts wall seconds on the learner's clock,
// the CPU seconds of all processes together (the learner's own plus what each
// actor last reported), or modeled seconds (costs/cost_profile.h: the
// learner's own charges plus each actor's, as of its last report). Actors
// turn the learner's "seconds remaining" into a Deadline on their own
// monotonic clock (wall) or into a limit on their own charges (modeled).
//
//   GlobalBudget budget(BudgetKind::kWall, 60.0, RealClock::Get());
//   budget.Start();
//   Deadline deadline = Deadline::In(clock, budget.Remaining());
//   while (!deadline.Passed()) { ... }
#ifndef PONDER_COMMON_GLOBAL_BUDGET_H_
#define PONDER_COMMON_GLOBAL_BUDGET_H_

#include <map>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/clock.h"

namespace ponder {

enum class BudgetKind { kWall, kCpu, kModeled };

// "wall", "cpu" or "modeled"; anything else is InvalidArgument naming
// --budget_kind.
absl::StatusOr<BudgetKind> ParseBudgetKind(std::string_view text);
const char* BudgetKindName(BudgetKind kind);
// Flag syntax (absl/flags/marshalling.h): wall, cpu or modeled.
bool AbslParseFlag(absl::string_view text, BudgetKind* kind,
                   std::string* error);
std::string AbslUnparseFlag(BudgetKind kind);

// A point in time on one process's monotonic wall clock.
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

class GlobalBudget {
 public:
  // `clock` is the learner's and must outlive the budget.
  GlobalBudget(BudgetKind kind, double budget_seconds, Clock* clock);

  // Starts counting now. Used() is 0 before. A resumed run starts with
  // what the learner's earlier processes used: for a wall budget the whole
  // run's seconds, for a CPU budget the learner's own CPU seconds (its
  // peers' come with ReportPeer), for a modeled one nothing (its charges
  // follow from counts).
  void Start(double spent_before = 0.0);
  bool started() const { return started_; }

  // The seconds of the budget's kind (CPU or modeled) process `peer` has
  // spent since the budget started, as it last reported. Ignored for wall
  // budgets; a smaller figure than the last one for the same peer is ignored
  // (reports can arrive out of order).
  void ReportPeer(int peer, double seconds);
  // The learner's own modeled seconds since the budget started (modeled
  // budgets only; the learner's CPU seconds come from its clock).
  void SetOwnModeled(double seconds) { own_modeled_ = seconds; }

  // Seconds into the budget.
  double Used() const;
  // budget_seconds() - Used(); negative once overrun.
  double Remaining() const { return budget_seconds_ - Used(); }
  bool Exhausted() const { return started_ && Remaining() <= 0.0; }
  // Max(0, Used() - budget_seconds()).
  double Overshoot() const;

  BudgetKind kind() const { return kind_; }
  double budget_seconds() const { return budget_seconds_; }

 private:
  BudgetKind kind_;
  double budget_seconds_;
  Clock* clock_;
  bool started_ = false;
  double start_wall_ = 0.0;
  double start_cpu_ = 0.0;
  double spent_before_ = 0.0;
  double own_modeled_ = 0.0;
  std::map<int, double> peer_seconds_;
};

}  // namespace ponder

#endif  // PONDER_COMMON_GLOBAL_BUDGET_H_
