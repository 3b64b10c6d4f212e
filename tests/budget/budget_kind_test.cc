// The budget kind's names, flag text and wire values.
#include "budget/budget_kind.h"

#include <string>

#include "gtest/gtest.h"
#include "proto/ponder.pb.h"

namespace ponder {
namespace {

constexpr BudgetKind kKinds[] = {BudgetKind::kWall, BudgetKind::kCpu,
                                 BudgetKind::kModeled};

TEST(BudgetKindTest, ParsesKinds) {
  EXPECT_EQ(*ParseBudgetKind("wall"), BudgetKind::kWall);
  EXPECT_EQ(*ParseBudgetKind("cpu"), BudgetKind::kCpu);
  EXPECT_EQ(*ParseBudgetKind("modeled"), BudgetKind::kModeled);
  absl::StatusOr<BudgetKind> bad = ParseBudgetKind("gpu");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("--budget_kind"), std::string::npos);
}

TEST(BudgetKindTest, NamesAndFlagTextReadBack) {
  for (BudgetKind kind : kKinds) {
    EXPECT_EQ(*ParseBudgetKind(BudgetKindName(kind)), kind);
    BudgetKind parsed = BudgetKind::kWall;
    std::string error;
    ASSERT_TRUE(AbslParseFlag(AbslUnparseFlag(kind), &parsed, &error));
    EXPECT_EQ(parsed, kind);
  }
  BudgetKind untouched = BudgetKind::kCpu;
  std::string error;
  EXPECT_FALSE(AbslParseFlag("Wall", &untouched, &error));
  EXPECT_EQ(untouched, BudgetKind::kCpu);
  EXPECT_NE(error.find("--budget_kind"), std::string::npos);
}

TEST(BudgetKindTest, WireValuesReadBack) {
  EXPECT_EQ(ToProto(BudgetKind::kWall), proto::BUDGET_KIND_WALL);
  EXPECT_EQ(ToProto(BudgetKind::kCpu), proto::BUDGET_KIND_CPU);
  EXPECT_EQ(ToProto(BudgetKind::kModeled), proto::BUDGET_KIND_MODELED);
  for (BudgetKind kind : kKinds) EXPECT_EQ(FromProto(ToProto(kind)), kind);
  EXPECT_EQ(FromProto(proto::BUDGET_KIND_UNSPECIFIED), BudgetKind::kWall);
}

TEST(BudgetKindTest, OnlyAModeledBudgetIsPriced) {
  EXPECT_FALSE(IsPriced(BudgetKind::kWall));
  EXPECT_FALSE(IsPriced(BudgetKind::kCpu));
  EXPECT_TRUE(IsPriced(BudgetKind::kModeled));
}

}  // namespace
}  // namespace ponder
