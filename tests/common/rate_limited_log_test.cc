#include "common/rate_limited_log.h"

#include <optional>
#include <string>

#include "common/clock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

TEST(RateLimitedLogTest, LogsTheBurstInFullThenOneLinePerInterval) {
  SimulatedClock clock;
  RateLimitedLog log(&clock, {.burst = 2, .interval_s = 10.0});
  EXPECT_EQ(log.Admit("a"), "a");
  EXPECT_EQ(log.Admit("b"), "b");
  // A flood within the interval leaves everything out.
  for (int i = 0; i < 1000; ++i) {
    clock.AdvanceWall(0.001);
    EXPECT_EQ(log.Admit("flood"), std::nullopt);
  }
  clock.AdvanceWall(10.0);
  std::optional<std::string> line = log.Admit("latest");
  ASSERT_TRUE(line.has_value());
  EXPECT_EQ(*line,
            "latest (1000 more like it left out of the log since the "
            "last)");
  // The count starts again from the line written.
  clock.AdvanceWall(1.0);
  EXPECT_EQ(log.Admit("x"), std::nullopt);
  clock.AdvanceWall(9.0);
  EXPECT_EQ(*log.Admit("y"),
            "y (1 more like it left out of the log since the "
            "last)");
}

TEST(RateLimitedLogTest, AQuietPeerAfterTheBurstIsLoggedWithoutACount) {
  SimulatedClock clock;
  RateLimitedLog log(&clock, {.burst = 1, .interval_s = 5.0});
  EXPECT_EQ(log.Admit("first"), "first");
  clock.AdvanceWall(6.0);
  EXPECT_EQ(log.Admit("much later"), "much later");
}

TEST(RateLimitedLogTest, AZeroBurstStillWritesOneLinePerInterval) {
  SimulatedClock clock;
  RateLimitedLog log(&clock, {.burst = 0, .interval_s = 5.0});
  EXPECT_EQ(log.Admit("one"), "one");
  EXPECT_EQ(log.Admit("two"), std::nullopt);
  clock.AdvanceWall(5.0);
  EXPECT_EQ(*log.Admit("three"),
            "three (1 more like it left out of the log since the last)");
}

}  // namespace
}  // namespace ponder
