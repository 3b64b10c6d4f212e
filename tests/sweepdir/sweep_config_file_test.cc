// sweep.json: written once even by processes racing on a shared volume,
// and read back.
#include "sweepdir/sweep_config_file.h"

#include <filesystem>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::ElementsAre;

TEST(WriteSweepConfigIfAbsentTest, WritesOnceAndLeavesNoDrafts) {
  const std::string dir = ::testing::TempDir() + "/sweep_spec_if_absent";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  SweepConfig first{.n_mcts = {2}, .seeds = {1}};
  SweepConfig second{.n_mcts = {4}, .seeds = {1}};
  EXPECT_EQ(WriteSweepConfigIfAbsent(dir, first).value_or(false), true);
  EXPECT_EQ(WriteSweepConfigIfAbsent(dir, second).value_or(true), false);
  absl::StatusOr<SweepConfig> stored = ReadSweepConfig(dir);
  ASSERT_TRUE(stored.ok()) << stored.status();
  EXPECT_THAT(stored->n_mcts, ElementsAre(2));
  int files = 0;
  for ([[maybe_unused]] const auto& entry :
       std::filesystem::directory_iterator(dir)) {
    ++files;
  }
  EXPECT_EQ(files, 1);
}

}  // namespace
}  // namespace ponder
