#include "net/network.h"

#include <cmath>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/net/test_util.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

std::vector<float> RandomObservations(int count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal(0.0f, 2.0f);
  std::vector<float> values(count);
  for (float& value : values) value = normal(rng);
  return values;
}

TEST(NetworkOptionsTest, RejectsNonPositiveSizes) {
  for (NetworkOptions options :
       {NetworkOptions{.observation_size = 0, .num_actions = 2},
        NetworkOptions{.observation_size = 4, .num_actions = 0},
        NetworkOptions{
            .observation_size = 4, .num_actions = 2, .hidden_units = 0},
        NetworkOptions{
            .observation_size = 4, .num_actions = 2, .hidden_layers = 0}}) {
    absl::StatusOr<PolicyValueNetwork> network =
        PolicyValueNetwork::Create(options, 1);
    EXPECT_EQ(network.status().code(), absl::StatusCode::kInvalidArgument)
        << options.ShapeString();
  }
}

TEST(NetworkTest, PaperShapeHasTheDocumentedParameterCount) {
  PolicyValueNetwork network =
      MakeNetwork({.observation_size = 4, .num_actions = 2}, 1);
  // Two 256-unit layers and a 3-output head (2 logits + value), W then b.
  EXPECT_EQ(network.parameter_count(),
            (4 * 256 + 256) + (256 * 256 + 256) + (256 * 3 + 3));
  EXPECT_EQ(network.parameters().values.size(), network.parameter_count());
}

TEST(NetworkTest, SameSeedSameWeightsDifferentSeedDifferent) {
  const NetworkOptions options{.observation_size = 3, .num_actions = 4};
  PolicyValueNetwork a = MakeNetwork(options, 7);
  PolicyValueNetwork b = MakeNetwork(options, 7);
  PolicyValueNetwork c = MakeNetwork(options, 8);
  EXPECT_EQ(a.parameters().values, b.parameters().values);
  EXPECT_EQ(a.parameters().ContentHash(), b.parameters().ContentHash());
  EXPECT_NE(a.parameters().values, c.parameters().values);
  EXPECT_NE(a.parameters().ContentHash(), c.parameters().ContentHash());
}

TEST(NetworkTest, ContentHashSeesTwoSignFlipsAtOddPositions) {
  PolicyValueNetwork network =
      MakeNetwork({.observation_size = 4, .num_actions = 2}, 1);
  Parameters flipped = network.parameters();
  flipped.values[1] = -flipped.values[1];
  flipped.values[1001] = -flipped.values[1001];
  EXPECT_NE(flipped.ContentHash(), network.parameters().ContentHash());
}

// Recomputes the forward pass in double from the documented layout.
TEST(NetworkTest, ForwardFollowsTheDocumentedLayout) {
  const NetworkOptions options{.observation_size = 3,
                               .num_actions = 2,
                               .hidden_units = 5,
                               .hidden_layers = 2};
  PolicyValueNetwork network = MakeNetwork(options, 11);
  const std::vector<float>& w = network.parameters().values;
  const std::vector<float> observation = RandomObservations(3, 5);

  std::vector<double> x(observation.begin(), observation.end());
  size_t offset = 0;
  const int sizes[] = {3, 5, 5, 3};
  for (int l = 0; l < 3; ++l) {
    const int in = sizes[l], out = sizes[l + 1];
    std::vector<double> y(out, 0.0);
    for (int o = 0; o < out; ++o) {
      for (int i = 0; i < in; ++i) y[o] += w[offset + o + i * out] * x[i];
      y[o] += w[offset + in * out + o];
      if (l < 2 && y[o] <= 0.0) y[o] = std::expm1(y[o]);
    }
    offset += in * out + out;
    x = y;
  }
  ASSERT_EQ(offset, network.parameter_count());

  float logits[2], value;
  network.Forward(observation, 1, absl::MakeSpan(logits),
                  absl::MakeSpan(&value, 1));
  EXPECT_NEAR(logits[0], x[0], 1e-5);
  EXPECT_NEAR(logits[1], x[1], 1e-5);
  EXPECT_NEAR(value, x[2], 1e-5);
}

TEST(NetworkTest, BatchForwardEqualsPerSampleForward) {
  const NetworkOptions options{.observation_size = 4, .num_actions = 3};
  PolicyValueNetwork network = MakeNetwork(options, 2);
  constexpr int kBatch = 16;
  const std::vector<float> observations = RandomObservations(kBatch * 4, 9);
  std::vector<float> logits(kBatch * 3), values(kBatch);
  network.Forward(observations, kBatch, absl::MakeSpan(logits),
                  absl::MakeSpan(values));
  for (int s = 0; s < kBatch; ++s) {
    float one_logits[3], one_value;
    network.Forward(absl::MakeConstSpan(observations).subspan(s * 4, 4), 1,
                    absl::MakeSpan(one_logits), absl::MakeSpan(&one_value, 1));
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(one_logits[a], logits[s * 3 + a],
                  1e-5 * (1 + std::abs(logits[s * 3 + a])));
    }
    EXPECT_NEAR(one_value, values[s], 1e-5 * (1 + std::abs(values[s])));
  }
}

TEST(NetworkTest, PriorsAreSoftmaxOfLogitsAndSumToOne) {
  const NetworkOptions options{.observation_size = 2, .num_actions = 9};
  PolicyValueNetwork network = MakeNetwork(options, 3);
  constexpr int kBatch = 5;
  const std::vector<float> observations = RandomObservations(kBatch * 2, 4);
  std::vector<float> priors(kBatch * 9), logits(kBatch * 9);
  std::vector<float> values(kBatch), forward_values(kBatch);
  network.Evaluate(observations, kBatch, absl::MakeSpan(priors),
                   absl::MakeSpan(values));
  network.Forward(observations, kBatch, absl::MakeSpan(logits),
                  absl::MakeSpan(forward_values));
  EXPECT_EQ(values, forward_values);
  for (int s = 0; s < kBatch; ++s) {
    double sum = 0.0, exp_sum = 0.0;
    for (int a = 0; a < 9; ++a) exp_sum += std::exp(logits[s * 9 + a]);
    for (int a = 0; a < 9; ++a) {
      EXPECT_GT(priors[s * 9 + a], 0.0f);
      EXPECT_NEAR(priors[s * 9 + a], std::exp(logits[s * 9 + a]) / exp_sum,
                  1e-6);
      sum += priors[s * 9 + a];
    }
    EXPECT_NEAR(sum, 1.0, 1e-6);
  }
}

TEST(NetworkTest, ShapeMismatchFillsNaNInsideTheSpans) {
  PolicyValueNetwork network =
      MakeNetwork({.observation_size = 4, .num_actions = 2}, 1);
  const std::vector<float> observation(3, 0.0f);  // one value short
  float priors[2] = {0, 0}, value = 0;
  network.Evaluate(observation, 1, absl::MakeSpan(priors),
                   absl::MakeSpan(&value, 1));
  EXPECT_TRUE(std::isnan(priors[0]) && std::isnan(priors[1]));
  EXPECT_TRUE(std::isnan(value));
}

TEST(NetworkTest, SetParametersValidatesAndLeavesNetworkUntouched) {
  const NetworkOptions options{.observation_size = 4, .num_actions = 2};
  PolicyValueNetwork network = MakeNetwork(options, 1);
  const uint64_t hash = network.parameters().ContentHash();

  Parameters wrong_size = network.parameters();
  wrong_size.values.pop_back();
  absl::Status status = network.SetParameters(wrong_size);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("needs"));

  Parameters not_finite = network.parameters();
  not_finite.values[10] = std::nanf("");
  not_finite.version = 99;
  status = network.SetParameters(not_finite);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("parameter 10"));
  EXPECT_EQ(network.parameters().ContentHash(), hash);
  EXPECT_EQ(network.parameters().version, 0u);

  PolicyValueNetwork other = MakeNetwork(options, 2);
  Parameters shipped = other.parameters();
  shipped.version = 42;
  ASSERT_TRUE(network.SetParameters(shipped).ok());
  EXPECT_EQ(network.parameters().version, 42u);
  EXPECT_EQ(network.parameters().ContentHash(), shipped.ContentHash());
}

TEST(NetworkTest, MovedAndCopiedNetworksComputeTheSame) {
  const NetworkOptions options{.observation_size = 4, .num_actions = 2};
  PolicyValueNetwork original = MakeNetwork(options, 5);
  const std::vector<float> observations = RandomObservations(8 * 4, 1);
  std::vector<float> expected(8 * 2), expected_values(8);
  original.Evaluate(observations, 8, absl::MakeSpan(expected),
                    absl::MakeSpan(expected_values));

  PolicyValueNetwork copy = original;
  PolicyValueNetwork moved = std::move(original);
  for (PolicyValueNetwork* network : {&copy, &moved}) {
    std::vector<float> priors(8 * 2), values(8);
    network->Evaluate(observations, 8, absl::MakeSpan(priors),
                      absl::MakeSpan(values));
    EXPECT_EQ(priors, expected);
    EXPECT_EQ(values, expected_values);
  }

  // NOLINTNEXTLINE(bugprone-use-after-move): the moved-from state is defined.
  std::vector<float> priors(8 * 2), values(8);
  original.Evaluate(observations, 8, absl::MakeSpan(priors),
                    absl::MakeSpan(values));
  EXPECT_TRUE(std::isnan(priors[0]) && std::isnan(values[7]));
}

}  // namespace
}  // namespace ponder
