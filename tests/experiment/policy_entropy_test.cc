#include "experiment/policy_entropy.h"

#include <cmath>
#include <filesystem>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "net/checkpoint.h"
#include "net/network.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

std::string SaveNetwork(const std::string& name, int observation_size,
                        bool zero_weights) {
  const NetworkOptions shape{.observation_size = observation_size,
                             .num_actions = 9,
                             .hidden_units = 16,
                             .hidden_layers = 2};
  absl::StatusOr<PolicyValueNetwork> network =
      PolicyValueNetwork::Create(shape, /*seed=*/5);
  EXPECT_TRUE(network.ok());
  Checkpoint checkpoint;
  checkpoint.shape = shape;
  checkpoint.parameters = network->parameters();
  if (zero_weights) {
    for (float& value : checkpoint.parameters.values) value = 0.0f;
  }
  const size_t count = checkpoint.parameters.values.size();
  checkpoint.adam_m.assign(count, 0.0f);
  checkpoint.adam_v.assign(count, 0.0f);
  const std::string path = ::testing::TempDir() + "/" + name;
  EXPECT_TRUE(WriteCheckpoint(path, checkpoint).ok());
  return path;
}

TEST(PolicyEntropyTest, ZeroWeightsGiveTheUniformPolicysEntropyEverywhere) {
  absl::StatusOr<EntropyGrid> grid = ComputeEntropyGrid(
      SaveNetwork("zero.bin", 2, true), {.half_width = 4, .points = 5});
  ASSERT_TRUE(grid.ok()) << grid.status();
  ASSERT_EQ(grid->entropy.size(), 25u);
  EXPECT_EQ(grid->xs.front(), -4);
  EXPECT_EQ(grid->ys.back(), 4);
  for (double entropy : grid->entropy) {
    EXPECT_NEAR(entropy, std::log(9.0), 1e-5);
  }
}

TEST(PolicyEntropyTest, TrainedShapeStaysWithinBoundsAndVaries) {
  absl::StatusOr<EntropyGrid> grid = ComputeEntropyGrid(
      SaveNetwork("random.bin", 2, false), {.half_width = 8, .points = 9});
  ASSERT_TRUE(grid.ok()) << grid.status();
  double low = 1e9, high = -1e9;
  for (double entropy : grid->entropy) {
    EXPECT_GE(entropy, 0.0);
    EXPECT_LE(entropy, std::log(9.0) + 1e-6);
    low = std::min(low, entropy);
    high = std::max(high, entropy);
  }
  EXPECT_LT(low, high);  // the policy depends on the ball's position
  EXPECT_THAT(EntropyGridCsv(*grid), HasSubstr("x,y,entropy\n"));
}

TEST(PolicyEntropyTest, ErrorsNameTheProblem) {
  absl::StatusOr<EntropyGrid> one_input =
      ComputeEntropyGrid(SaveNetwork("one.bin", 1, false), {});
  ASSERT_FALSE(one_input.ok());
  EXPECT_THAT(one_input.status().message(), HasSubstr("two"));
  EXPECT_FALSE(ComputeEntropyGrid("/nonexistent/t1.bin", {}).ok());
  EXPECT_FALSE(ComputeEntropyGrid(SaveNetwork("p.bin", 2, false),
                                  {.half_width = 1, .points = 1})
                   .ok());
}

}  // namespace
}  // namespace ponder
