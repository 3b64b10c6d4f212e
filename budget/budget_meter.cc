#include "budget/budget_meter.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "budget/deadline.h"

namespace ponder {
namespace {

// Wall seconds on the learner's clock; an actor's share is a deadline on
// its own.
class WallMeter final : public BudgetMeter {
 public:
  WallMeter(double budget_seconds, Clock* clock)
      : BudgetMeter(BudgetKind::kWall, budget_seconds, clock) {}

  void StartShare(double remaining, const OperationCounts&) override {
    deadline_ = Deadline::In(clock(), remaining);
  }
  bool ShareSpent(const OperationCounts&) const override {
    return deadline_.Passed();
  }
  const char* share_end() const override { return "the deadline"; }
  CategorySeconds ChargedSplit(
      const LedgerTotals& measured,
      const std::optional<CategorySeconds>&) const override {
    return measured.wall;
  }
  bool ChargesOthersLoad() const override { return true; }

 private:
  void StartOwn(double used_before, const LedgerTotals&) override {
    used_before_ = used_before;
    start_ = clock()->WallSeconds();
  }
  double OwnSeconds() const override {
    return used_before_ + clock()->WallSeconds() - start_;
  }

  double used_before_ = 0.0;
  double start_ = 0.0;
  Deadline deadline_;
};

// The CPU seconds of every process: the learner's from its clock, each
// actor's from its ledger reports. Actors wait for Stop.
class CpuMeter final : public BudgetMeter {
 public:
  CpuMeter(double budget_seconds, Clock* clock)
      : BudgetMeter(BudgetKind::kCpu, budget_seconds, clock) {}

  void ChargePeerLedger(int peer, const LedgerTotals& ledger) override {
    ReportPeer(peer, ledger.cpu.Total());
  }
  bool ChargesLedgers() const override { return true; }
  CategorySeconds ChargedSplit(
      const LedgerTotals& measured,
      const std::optional<CategorySeconds>&) const override {
    return measured.cpu;
  }

 private:
  void StartOwn(double, const LedgerTotals& learner_before) override {
    used_before_ = learner_before.cpu.Total();
    start_ = clock()->CpuSeconds();
  }
  double OwnSeconds() const override {
    return used_before_ + clock()->CpuSeconds() - start_;
  }

  double used_before_ = 0.0;
  double start_ = 0.0;
};

// Every process's operations at the prices' rates; an actor's share is a
// limit on its own charges.
class ModeledMeter final : public BudgetMeter {
 public:
  ModeledMeter(double budget_seconds, Clock* clock, Prices prices)
      : BudgetMeter(BudgetKind::kModeled, budget_seconds, clock),
        prices_(std::move(prices)) {}

  void ChargeLearner(const OperationCounts& counts) override {
    own_ = Charged(counts);
  }
  void ChargePeerCounts(int peer, const OperationCounts& counts) override {
    ReportPeer(peer, Charged(counts));
  }
  const Prices* prices() const override { return &prices_; }

  void StartShare(double remaining,
                  const OperationCounts& slot_before) override {
    // Nothing is played before Start, so all that is left is this actor's,
    // beyond what its slot's earlier processes charged.
    limit_ = remaining + Charged(slot_before);
  }
  void UpdateShare(double charged_then, double remaining) override {
    limit_ = charged_then + remaining;
  }
  double Charged(const OperationCounts& counts) const override {
    return prices_.rates.Seconds(counts);
  }
  bool ShareSpent(const OperationCounts& counts) const override {
    return Charged(counts) >= limit_;
  }
  bool ChecksWithinEpisodes() const override {
    return prices_.rates.check == BudgetCheck::kEveryCharge;
  }
  const char* share_end() const override { return "the modeled budget"; }
  CategorySeconds ChargedSplit(
      const LedgerTotals&,
      const std::optional<CategorySeconds>& priced) const override {
    return priced.value_or(CategorySeconds());
  }
  bool ChargesMachineTime() const override { return false; }

 private:
  void StartOwn(double, const LedgerTotals&) override { own_ = 0.0; }
  double OwnSeconds() const override { return own_; }

  Prices prices_;
  double own_ = 0.0;
  double limit_ = std::numeric_limits<double>::infinity();
};

}  // namespace

std::unique_ptr<BudgetMeter> BudgetMeter::Make(BudgetKind kind,
                                               double budget_seconds,
                                               Clock* clock,
                                               std::optional<Prices> prices) {
  switch (kind) {
    case BudgetKind::kCpu:
      return std::make_unique<CpuMeter>(budget_seconds, clock);
    case BudgetKind::kModeled:
      return std::make_unique<ModeledMeter>(
          budget_seconds, clock, std::move(prices).value_or(Prices()));
    case BudgetKind::kWall:
      break;
  }
  return std::make_unique<WallMeter>(budget_seconds, clock);
}

void BudgetMeter::Start(double used_before,
                        const LedgerTotals& learner_before) {
  started_ = true;
  peer_seconds_.clear();
  StartOwn(used_before, learner_before);
}

void BudgetMeter::ReportPeer(int peer, double seconds) {
  if (!started_) return;
  double& known = peer_seconds_[peer];
  known = std::max(known, seconds);
}

double BudgetMeter::Used() const {
  if (!started_) return 0.0;
  double used = OwnSeconds();
  for (const auto& [peer, seconds] : peer_seconds_) used += seconds;
  return used;
}

absl::StatusOr<std::optional<CostProfile>> CostProfileFor(
    BudgetKind kind, absl::string_view cost_profile) {
  if (!IsPriced(kind)) return std::nullopt;
  return CostProfile::Load(cost_profile);
}

}  // namespace ponder
