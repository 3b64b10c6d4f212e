// What each kind's meter charges, on the learner's side and an actor's, and
// what it tells reports and sweeps.
#include "budget/budget_meter.h"

#include <cmath>
#include <memory>

#include "budget/deadline.h"
#include "common/clock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

TEST(DeadlineTest, PassesWhenTheClockReachesIt) {
  SimulatedClock clock;
  clock.AdvanceWall(100.0);
  Deadline deadline = Deadline::In(&clock, 5.0);
  EXPECT_FALSE(deadline.Passed());
  EXPECT_DOUBLE_EQ(deadline.Remaining(), 5.0);
  clock.AdvanceWall(4.9);
  EXPECT_FALSE(deadline.Passed());
  clock.AdvanceWall(0.1);
  EXPECT_TRUE(deadline.Passed());
}

TEST(DeadlineTest, DefaultNeverPasses) {
  Deadline never;
  EXPECT_FALSE(never.Passed());
  EXPECT_TRUE(std::isinf(never.Remaining()));
}

// Rates easy to add up: a trace costs 1 s, a real step 10 s, an update 100.
Prices HandPrices(BudgetCheck check = BudgetCheck::kEveryCharge) {
  Prices prices;
  prices.cost_profile = "hand";
  prices.rates.trace = 1.0;
  prices.rates.real_step = 10.0;
  prices.rates.update = 100.0;
  prices.rates.check = check;
  return prices;
}

OperationCounts Counts(int64_t traces, int64_t real_steps,
                       int64_t updates = 0) {
  OperationCounts counts;
  counts.traces = traces;
  counts.real_steps = real_steps;
  counts.updates = updates;
  return counts;
}

LedgerTotals CpuLedger(double seconds) {
  LedgerTotals ledger;
  ledger.cpu[TimeCategory::kPlan] = seconds;
  ledger.wall[TimeCategory::kPlan] = 1000.0;  // never charged by CPU
  return ledger;
}

TEST(BudgetMeterTest, EachKindIsMadeByTheFactory) {
  for (BudgetKind kind :
       {BudgetKind::kWall, BudgetKind::kCpu, BudgetKind::kModeled}) {
    EXPECT_EQ(BudgetMeter::Make(kind, 1.0, nullptr)->kind(), kind);
  }
}

TEST(WallMeterTest, CountsFromStart) {
  SimulatedClock clock;
  auto budget = BudgetMeter::Make(BudgetKind::kWall, 10.0, &clock);
  clock.AdvanceWall(3.0);  // waiting for actors: not counted
  EXPECT_DOUBLE_EQ(budget->Used(), 0.0);
  EXPECT_FALSE(budget->Exhausted());
  budget->Start();
  clock.AdvanceWall(9.0);
  EXPECT_DOUBLE_EQ(budget->Remaining(), 1.0);
  EXPECT_FALSE(budget->Exhausted());
  clock.AdvanceWall(1.25);
  EXPECT_TRUE(budget->Exhausted());
  EXPECT_DOUBLE_EQ(budget->Used(), 10.25);
}

TEST(WallMeterTest, ChargesNeitherPeersNorCounts) {
  SimulatedClock clock;
  auto budget =
      BudgetMeter::Make(BudgetKind::kWall, 10.0, &clock, HandPrices());
  budget->Start();
  budget->ChargeLearner(Counts(5, 5, 5));
  budget->ChargePeerLedger(0, CpuLedger(50.0));
  budget->ChargePeerCounts(0, Counts(5, 5));
  EXPECT_DOUBLE_EQ(budget->Used(), 0.0);
  EXPECT_EQ(budget->prices(), nullptr);
}

TEST(WallMeterTest, AResumedRunGoesOnFromTheBudgetUsed) {
  SimulatedClock clock;
  auto budget = BudgetMeter::Make(BudgetKind::kWall, 10.0, &clock);
  budget->Start(/*used_before=*/4.0, CpuLedger(2.0));
  clock.Advance(1.0);
  EXPECT_DOUBLE_EQ(budget->Used(), 5.0);
}

TEST(WallMeterTest, AnActorsShareIsADeadlineOnItsClock) {
  SimulatedClock clock;
  clock.AdvanceWall(50.0);
  auto share = BudgetMeter::Make(BudgetKind::kWall, 10.0, &clock);
  EXPECT_FALSE(share->ShareSpent(OperationCounts()));  // before Start
  share->StartShare(/*remaining=*/2.0, Counts(1000, 1000));
  share->UpdateShare(0.0, 100.0);  // acks say nothing to a wall share
  EXPECT_TRUE(share->ChecksWithinEpisodes());
  EXPECT_FALSE(share->ShareSpent(Counts(1000, 1000)));
  clock.AdvanceWall(2.0);
  EXPECT_TRUE(share->ShareSpent(OperationCounts()));
  EXPECT_STREQ(share->share_end(), "the deadline");
  EXPECT_DOUBLE_EQ(share->Charged(Counts(3, 3)), 0.0);
}

TEST(CpuMeterTest, SumsEveryProcess) {
  SimulatedClock clock;
  auto budget = BudgetMeter::Make(BudgetKind::kCpu, 10.0, &clock);
  clock.AdvanceCpu(2.0);
  budget->Start();
  clock.AdvanceCpu(1.0);  // learner
  budget->ChargePeerLedger(0, CpuLedger(4.0));
  budget->ChargePeerLedger(1, CpuLedger(3.0));
  EXPECT_DOUBLE_EQ(budget->Used(), 8.0);
  // An older, smaller report does not take CPU back.
  budget->ChargePeerLedger(0, CpuLedger(3.5));
  EXPECT_DOUBLE_EQ(budget->Used(), 8.0);
  // Neither wall time nor counts use a CPU budget.
  clock.AdvanceWall(100.0);
  budget->ChargePeerCounts(1, Counts(100, 100));
  EXPECT_FALSE(budget->Exhausted());
  budget->ChargePeerLedger(1, CpuLedger(5.0));
  EXPECT_TRUE(budget->Exhausted());
}

TEST(CpuMeterTest, AResumedRunGoesOnFromTheLearnersCpuSeconds) {
  SimulatedClock clock;
  auto budget = BudgetMeter::Make(BudgetKind::kCpu, 10.0, &clock);
  // The peers' earlier seconds come with their reports, not here.
  budget->Start(/*used_before=*/7.0, CpuLedger(2.5));
  clock.AdvanceCpu(0.5);
  EXPECT_DOUBLE_EQ(budget->Used(), 3.0);
}

TEST(CpuMeterTest, AnActorWaitsForStop) {
  SimulatedClock clock;
  auto share = BudgetMeter::Make(BudgetKind::kCpu, 10.0, &clock);
  share->StartShare(1.0, OperationCounts());
  clock.Advance(100.0);
  EXPECT_FALSE(share->ShareSpent(Counts(1000, 1000)));
  EXPECT_TRUE(share->ChargesLedgers());
}

TEST(ModeledMeterTest, SumsTheLearnersAndEveryPeersCharges) {
  SimulatedClock clock;
  auto budget =
      BudgetMeter::Make(BudgetKind::kModeled, 100.0, &clock, HandPrices());
  budget->Start(/*used_before=*/40.0, CpuLedger(40.0));  // follows counts
  clock.Advance(1000.0);                          // real time does not count
  budget->ChargeLearner(Counts(0, 1, 0));         // 10
  budget->ChargePeerCounts(0, Counts(20, 3));     // 50
  budget->ChargePeerCounts(1, Counts(5, 1));      // 15
  budget->ChargePeerCounts(0, Counts(10, 3));     // older: ignored
  budget->ChargePeerLedger(1, CpuLedger(500.0));  // not charged
  EXPECT_DOUBLE_EQ(budget->Used(), 75.0);
  budget->ChargeLearner(Counts(0, 3, 0));  // the learner's figure replaces
  EXPECT_DOUBLE_EQ(budget->Used(), 95.0);
  EXPECT_FALSE(budget->Exhausted());
  budget->ChargePeerCounts(1, Counts(15, 1));
  EXPECT_TRUE(budget->Exhausted());
  EXPECT_DOUBLE_EQ(budget->Used(), 105.0);
}

TEST(ModeledMeterTest, AnActorsShareIsALimitOnItsOwnCharges) {
  auto share = BudgetMeter::Make(BudgetKind::kModeled, 100.0, nullptr,
                                 HandPrices(BudgetCheck::kBetweenEpisodes));
  EXPECT_FALSE(share->ShareSpent(Counts(1000, 1000)));  // before Start
  // The slot's earlier processes charged 12 s: 30 s are left beyond them.
  share->StartShare(/*remaining=*/30.0, Counts(2, 1));
  EXPECT_FALSE(share->ShareSpent(Counts(21, 2)));  // 41 s
  EXPECT_TRUE(share->ShareSpent(Counts(22, 2)));   // 42 s
  // A batch sent at 20 s, after which the learner says 5 s are left.
  share->UpdateShare(/*charged_then=*/20.0, /*remaining=*/5.0);
  EXPECT_FALSE(share->ShareSpent(Counts(4, 2)));  // 24 s
  EXPECT_TRUE(share->ShareSpent(Counts(5, 2)));   // 25 s
  EXPECT_DOUBLE_EQ(share->Charged(Counts(5, 2)), 25.0);
  EXPECT_FALSE(share->ChecksWithinEpisodes());
  EXPECT_STREQ(share->share_end(), "the modeled budget");
}

TEST(ModeledMeterTest, TellsItsPrices) {
  auto budget =
      BudgetMeter::Make(BudgetKind::kModeled, 100.0, nullptr, HandPrices());
  ASSERT_NE(budget->prices(), nullptr);
  EXPECT_EQ(budget->prices()->cost_profile, "hand");
  EXPECT_EQ(budget->prices()->rates.real_step, 10.0);
  EXPECT_TRUE(budget->ChecksWithinEpisodes());
}

TEST(BudgetMeterTest, ChargedSplitIsTheKindsClock) {
  LedgerTotals measured;
  measured.wall[TimeCategory::kPlan] = 1.0;
  measured.cpu[TimeCategory::kPlan] = 2.0;
  CategorySeconds priced;
  priced[TimeCategory::kPlan] = 3.0;
  auto split = [&](BudgetKind kind) {
    return BudgetMeter::Make(kind, 1.0, nullptr)
        ->ChargedSplit(measured, priced)[TimeCategory::kPlan];
  };
  EXPECT_EQ(split(BudgetKind::kWall), 1.0);
  EXPECT_EQ(split(BudgetKind::kCpu), 2.0);
  EXPECT_EQ(split(BudgetKind::kModeled), 3.0);
  EXPECT_EQ(BudgetMeter::Make(BudgetKind::kModeled, 1.0, nullptr)
                ->ChargedSplit(measured, std::nullopt)
                .Total(),
            0.0);
}

TEST(BudgetMeterTest, SaysHowRunsMayShareAMachine) {
  auto wall = BudgetMeter::Make(BudgetKind::kWall, 1.0, nullptr);
  auto cpu = BudgetMeter::Make(BudgetKind::kCpu, 1.0, nullptr);
  auto modeled = BudgetMeter::Make(BudgetKind::kModeled, 1.0, nullptr);
  EXPECT_TRUE(wall->ChargesMachineTime());
  EXPECT_TRUE(cpu->ChargesMachineTime());
  EXPECT_FALSE(modeled->ChargesMachineTime());
  EXPECT_TRUE(wall->ChargesOthersLoad());
  EXPECT_FALSE(cpu->ChargesOthersLoad());
  EXPECT_FALSE(modeled->ChargesOthersLoad());
  EXPECT_FALSE(wall->ChargesLedgers());
  EXPECT_FALSE(modeled->ChargesLedgers());
}

TEST(CostProfileForTest, LoadsAProfileForAModeledBudgetOnly) {
  absl::StatusOr<std::optional<CostProfile>> none =
      CostProfileFor(BudgetKind::kWall, "no such profile");
  ASSERT_TRUE(none.ok()) << none.status();
  EXPECT_FALSE(none->has_value());
  absl::StatusOr<std::optional<CostProfile>> paper =
      CostProfileFor(BudgetKind::kModeled, "paper2019");
  ASSERT_TRUE(paper.ok()) << paper.status();
  ASSERT_TRUE(paper->has_value());
  EXPECT_EQ((*paper)->name(), "paper2019");
  EXPECT_FALSE(CostProfileFor(BudgetKind::kModeled, "no such profile").ok());
}

}  // namespace
}  // namespace ponder
