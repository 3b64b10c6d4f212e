#include "common/global_budget.h"

#include <cmath>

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

TEST(GlobalBudgetTest, WallBudgetCountsFromStart) {
  SimulatedClock clock;
  GlobalBudget budget(BudgetKind::kWall, 10.0, &clock);
  clock.AdvanceWall(3.0);  // waiting for actors: not counted
  EXPECT_DOUBLE_EQ(budget.Used(), 0.0);
  EXPECT_FALSE(budget.Exhausted());
  budget.Start();
  clock.AdvanceWall(9.0);
  EXPECT_DOUBLE_EQ(budget.Remaining(), 1.0);
  EXPECT_FALSE(budget.Exhausted());
  clock.AdvanceWall(1.25);
  EXPECT_TRUE(budget.Exhausted());
  EXPECT_DOUBLE_EQ(budget.Overshoot(), 0.25);
}

TEST(GlobalBudgetTest, CpuBudgetSumsEveryProcess) {
  SimulatedClock clock;
  GlobalBudget budget(BudgetKind::kCpu, 10.0, &clock);
  clock.AdvanceCpu(2.0);
  budget.Start();
  clock.AdvanceCpu(1.0);  // learner
  budget.ReportPeer(0, 4.0);
  budget.ReportPeer(1, 3.0);
  EXPECT_DOUBLE_EQ(budget.Used(), 8.0);
  // An older, smaller report does not take CPU back.
  budget.ReportPeer(0, 3.5);
  EXPECT_DOUBLE_EQ(budget.Used(), 8.0);
  // Wall time alone does not use a CPU budget.
  clock.AdvanceWall(100.0);
  EXPECT_FALSE(budget.Exhausted());
  budget.ReportPeer(1, 5.0);
  EXPECT_TRUE(budget.Exhausted());
  EXPECT_DOUBLE_EQ(budget.Overshoot(), 0.0);
}

TEST(GlobalBudgetTest, ParsesKinds) {
  EXPECT_EQ(*ParseBudgetKind("wall"), BudgetKind::kWall);
  EXPECT_EQ(*ParseBudgetKind("cpu"), BudgetKind::kCpu);
  absl::StatusOr<BudgetKind> bad = ParseBudgetKind("gpu");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("--budget_kind"), std::string::npos);
}

}  // namespace
}  // namespace ponder
