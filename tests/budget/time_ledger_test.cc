#include "budget/time_ledger.h"

#include "gtest/gtest.h"

namespace ponder {
namespace {

TEST(TimeLedgerTest, SwitchChargesTheIntervalToTheCategoryItLeaves) {
  SimulatedClock clock;
  TimeLedger ledger(&clock);
  clock.Advance(1.0);  // other
  ledger.Switch(TimeCategory::kWaiting);
  clock.AdvanceWall(2.0);  // waiting burns no CPU
  ledger.Switch(TimeCategory::kLearn);
  clock.Advance(3.0);
  LedgerTotals totals = ledger.Totals();
  EXPECT_DOUBLE_EQ(totals.wall[TimeCategory::kOther], 1.0);
  EXPECT_DOUBLE_EQ(totals.wall[TimeCategory::kWaiting], 2.0);
  EXPECT_DOUBLE_EQ(totals.wall[TimeCategory::kLearn], 3.0);
  EXPECT_DOUBLE_EQ(totals.cpu[TimeCategory::kWaiting], 0.0);
  EXPECT_DOUBLE_EQ(totals.cpu[TimeCategory::kLearn], 3.0);
  EXPECT_DOUBLE_EQ(totals.wall.Total(), clock.WallSeconds());
  EXPECT_DOUBLE_EQ(totals.cpu.Total(), clock.CpuSeconds());
}

TEST(TimeLedgerTest, ScopeRestoresThePreviousCategory) {
  SimulatedClock clock;
  TimeLedger ledger(&clock);
  ledger.Switch(TimeCategory::kWaiting);
  {
    LedgerScope scope(&ledger, TimeCategory::kMessaging);
    clock.Advance(0.5);
  }
  EXPECT_EQ(ledger.current(), TimeCategory::kWaiting);
  EXPECT_DOUBLE_EQ(ledger.Totals().wall[TimeCategory::kMessaging], 0.5);
}

TEST(TimeLedgerTest, SplitChargesKnownPartsAndTheRestToCurrent) {
  SimulatedClock clock;
  TimeLedger ledger(&clock);
  clock.AdvanceWall(10.0);
  clock.AdvanceCpu(5.0);
  CategorySeconds known;
  known[TimeCategory::kPlan] = 6.0;
  known[TimeCategory::kAct] = 2.0;
  ledger.ChargeSplit(known);
  LedgerTotals totals = ledger.Totals();
  EXPECT_DOUBLE_EQ(totals.wall[TimeCategory::kPlan], 6.0);
  EXPECT_DOUBLE_EQ(totals.wall[TimeCategory::kAct], 2.0);
  EXPECT_DOUBLE_EQ(totals.wall[TimeCategory::kOther], 2.0);
  // CPU in the same proportions as wall.
  EXPECT_DOUBLE_EQ(totals.cpu[TimeCategory::kPlan], 3.0);
  EXPECT_DOUBLE_EQ(totals.cpu.Total(), 5.0);
}

TEST(TimeLedgerTest, SplitLargerThanTheIntervalIsScaledDown) {
  SimulatedClock clock;
  TimeLedger ledger(&clock);
  clock.Advance(1.0);
  CategorySeconds known;
  known[TimeCategory::kPlan] = 3.0;
  known[TimeCategory::kAct] = 1.0;
  ledger.ChargeSplit(known);
  LedgerTotals totals = ledger.Totals();
  EXPECT_DOUBLE_EQ(totals.wall[TimeCategory::kPlan], 0.75);
  EXPECT_DOUBLE_EQ(totals.wall.Total(), 1.0);
}

TEST(TimeLedgerTest, RestartForgetsEarlierTime) {
  SimulatedClock clock;
  TimeLedger ledger(&clock);
  clock.Advance(4.0);
  ledger.Restart();
  clock.Advance(1.0);
  EXPECT_DOUBLE_EQ(ledger.Totals().wall.Total(), 1.0);
}

}  // namespace
}  // namespace ponder
