#include "common/clock.h"

#include "gtest/gtest.h"

namespace ponder {
namespace {

TEST(ClockTest, RealWallTimeIsTheMonotonicClock) {
  const double before = MonotonicSeconds();
  const double wall = RealClock::Get()->WallSeconds();
  const double after = MonotonicSeconds();
  EXPECT_LE(before, wall);
  EXPECT_LE(wall, after);
}

TEST(ClockTest, ThreadCpuTimeAdvancesWithWork) {
  const double start = ThreadCpuSeconds();
  const double give_up = MonotonicSeconds() + 10.0;  // a stuck clock fails
  volatile double sink = 0.0;
  while (ThreadCpuSeconds() - start < 0.01 && MonotonicSeconds() < give_up) {
    sink = sink + 1.0;
  }
  EXPECT_GE(ThreadCpuSeconds() - start, 0.01);
  // The process's CPU time includes this thread's (read second, so later).
  const double thread = ThreadCpuSeconds();
  EXPECT_LE(thread, RealClock::Get()->CpuSeconds());
}

}  // namespace
}  // namespace ponder
