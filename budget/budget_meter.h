// The run's global time budget: one meter per budget kind, all asked the
// same questions, so that nothing outside budget/ asks which kind it is.
//
// The learner keeps one meter: it starts when every expected actor holds the
// first weights and counts what its kind charges: wall seconds on the
// learner's clock, the CPU seconds of all processes together (the learner's
// own plus what each actor last reported), or modeled seconds
// (budget/cost_profile.h: the learner's own charges plus each actor's, as of
// its last exact counts). An actor makes one from the learner's Start and
// keeps its share of the budget with it: a Deadline on its own monotonic
// clock (wall), a limit on its own charges (modeled), or nothing (CPU: it
// waits for Stop). Reports and sweeps ask a meter what its kind records and
// how its runs may share a machine.
//
//   std::unique_ptr<BudgetMeter> budget =
//       BudgetMeter::Make(BudgetKind::kWall, 60.0, RealClock::Get());
//   budget->Start();
//   while (!budget->Exhausted()) { ... }
#ifndef PONDER_BUDGET_BUDGET_METER_H_
#define PONDER_BUDGET_BUDGET_METER_H_

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "budget/budget_kind.h"
#include "budget/cost_profile.h"
#include "budget/operation_counts.h"
#include "budget/time_ledger.h"
#include "common/clock.h"

namespace ponder {

// What a modeled budget charges at: its cost profile's name and the
// profile's rates for this run.
struct Prices {
  std::string cost_profile;
  ChargeRates rates;
};

class BudgetMeter {
 public:
  // A meter of `kind` for `budget_seconds` on `clock`, which must outlive it
  // (a meter only asked what its kind charges may have none). A modeled
  // meter charges at `prices` (without, every operation is free); the other
  // kinds ignore them.
  static std::unique_ptr<BudgetMeter> Make(
      BudgetKind kind, double budget_seconds, Clock* clock,
      std::optional<Prices> prices = std::nullopt);
  virtual ~BudgetMeter() = default;
  BudgetMeter(const BudgetMeter&) = delete;
  BudgetMeter& operator=(const BudgetMeter&) = delete;

  BudgetKind kind() const { return kind_; }
  double budget_seconds() const { return budget_seconds_; }

  // --- The learner's side: the whole run's budget.

  // Starts counting now; Used() is 0 before. A resumed run passes what its
  // earlier processes recorded, the budget they used and the learner's own
  // ledger: a wall meter goes on from the budget used, a CPU meter from the
  // learner's CPU seconds (its peers' come with their reports), a modeled
  // meter from nothing (its charges follow from counts).
  void Start(double used_before = 0.0,
             const LedgerTotals& learner_before = LedgerTotals());
  bool started() const { return started_; }
  // The learner's own operations since the budget started.
  virtual void ChargeLearner(const OperationCounts& counts) {}
  // What actor `peer` has spent since the budget started, as it last said:
  // its ledger (every report) and its counts where they are exact (each
  // batch, its final report, a resumed slot), so that a modeled budget
  // stops a sync run at the same place however its reports are timed. A
  // figure below the last one for the same peer is ignored (reports can
  // arrive out of order).
  virtual void ChargePeerLedger(int peer, const LedgerTotals& ledger) {}
  virtual void ChargePeerCounts(int peer, const OperationCounts& counts) {}
  // Seconds into the budget.
  double Used() const;
  // budget_seconds() - Used(); negative once overrun.
  double Remaining() const { return budget_seconds_ - Used(); }
  bool Exhausted() const { return started_ && Remaining() <= 0.0; }
  // What the meter charges at, for the actors (who charge themselves) and
  // the reports; null but for a modeled meter.
  virtual const Prices* prices() const { return nullptr; }

  // --- An actor's side: its share of what the learner said is left.

  // At the learner's Start: `remaining` seconds are left, and this actor's
  // slot had charged `slot_before` in its earlier processes.
  virtual void StartShare(double remaining,
                          const OperationCounts& slot_before) {}
  // At a SampleAck: `remaining` seconds were left once the learner had
  // taken the batch sent when this actor had charged `charged_then`.
  virtual void UpdateShare(double charged_then, double remaining) {}
  // What this actor's own `counts` charge it (0 unless modeled).
  virtual double Charged(const OperationCounts& counts) const { return 0.0; }
  // Whether the share is spent once the actor's counts are `counts`: never
  // before StartShare, never for a CPU budget.
  virtual bool ShareSpent(const OperationCounts& counts) const { return false; }
  // Whether the share is looked at before every trace, or only between
  // episodes (as the paper's code did, so the last episode may overrun).
  virtual bool ChecksWithinEpisodes() const { return true; }
  // What ended a spent share, for the actor's log.
  virtual const char* share_end() const { return "the budget"; }
  // Whether the learner charges actors their ledgers, so they report often.
  virtual bool ChargesLedgers() const { return false; }

  // --- Reports and sweeps.

  // Of a process's measured seconds and its priced ones (modeled budgets),
  // those this kind charges.
  virtual CategorySeconds ChargedSplit(
      const LedgerTotals& measured,
      const std::optional<CategorySeconds>& priced) const = 0;
  // Whether what a run is charged depends on the machine: a modeled run's
  // does not, so its runs may share any machine and its real length has
  // nothing to do with its budget.
  virtual bool ChargesMachineTime() const { return true; }
  // Whether runs sharing a machine's cores are charged for one another's
  // load (a wall budget's are).
  virtual bool ChargesOthersLoad() const { return false; }

 protected:
  BudgetMeter(BudgetKind kind, double budget_seconds, Clock* clock)
      : kind_(kind), budget_seconds_(budget_seconds), clock_(clock) {}
  // A peer's seconds of this meter's kind (ignored before Start).
  void ReportPeer(int peer, double seconds);
  Clock* clock() const { return clock_; }

 private:
  // Begins counting this process's own seconds; Start's arguments.
  virtual void StartOwn(double used_before,
                        const LedgerTotals& learner_before) = 0;
  // This process's own seconds since the start, earlier processes'
  // included.
  virtual double OwnSeconds() const = 0;

  BudgetKind kind_;
  double budget_seconds_;
  Clock* clock_;
  bool started_ = false;
  std::map<int, double> peer_seconds_;
};

// The cost profile a budget of `kind` charges at, loaded from
// `cost_profile` (a built-in name or a file), or none for a kind that
// charges no prices.
absl::StatusOr<std::optional<CostProfile>> CostProfileFor(
    BudgetKind kind, absl::string_view cost_profile);

}  // namespace ponder

#endif  // PONDER_BUDGET_BUDGET_METER_H_
