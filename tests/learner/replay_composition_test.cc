// The replay buffer's share of samples from episodes the environment ended.
#include "learner/replay_composition.h"

#include "gtest/gtest.h"

namespace ponder {
namespace {

TEST(ReplayCompositionTest, FollowsTheBuffersFifoEviction) {
  ReplayComposition composition(/*capacity=*/10);
  EXPECT_EQ(composition.TerminatedShare(), 0.0);
  composition.Add(4, /*terminated=*/true);
  composition.Add(4, /*terminated=*/false);
  EXPECT_DOUBLE_EQ(composition.TerminatedShare(), 0.5);
  // 4 more evict 2 of the oldest (terminated) episode's samples.
  composition.Add(4, /*terminated=*/false);
  EXPECT_DOUBLE_EQ(composition.TerminatedShare(), 2.0 / 10.0);
  // An episode longer than the buffer leaves only itself.
  composition.Add(12, /*terminated=*/true);
  EXPECT_DOUBLE_EQ(composition.TerminatedShare(), 1.0);
  composition.Add(0, /*terminated=*/false);  // nothing added
  EXPECT_DOUBLE_EQ(composition.TerminatedShare(), 1.0);
}

}  // namespace
}  // namespace ponder
