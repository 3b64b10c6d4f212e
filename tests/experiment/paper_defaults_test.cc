#include "experiment/paper_defaults.h"

#include "gtest/gtest.h"

namespace ponder {
namespace {

TEST(PaperExplorationTest, ThePapersSchedulePerEnvironment) {
  const ExplorationSchedule cartpole = PaperExploration("cartpole").value();
  EXPECT_DOUBLE_EQ(cartpole.At(0), 0.8);
  EXPECT_DOUBLE_EQ(cartpole.At(500), 0.05);
  EXPECT_DOUBLE_EQ(PaperExploration("mountaincar")->At(2500), 2.75);
  EXPECT_DOUBLE_EQ(PaperExploration("racecar")->At(1500), 0.05);
  EXPECT_FALSE(PaperExploration("pong").ok());
}

}  // namespace
}  // namespace ponder
