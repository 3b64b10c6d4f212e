#include "net/gradients.h"

#include <cmath>
#include <vector>

#include "gtest/gtest.h"
#include "net/layout.h"
#include "tests/net/test_util.h"

namespace ponder {
namespace {

// Central differences in float on a small network: step 1e-2 keeps the
// rounding error (~1e-5) and the truncation error (~1e-4) well below the
// tolerance, while a wrong index or a missing term shows up at O(1e-1).
// 32 hidden units put the trunk on net/dense.h's blocked kernel where the
// build has one.
TEST(LossGradientTest, MatchesFiniteDifferences) {
  const NetworkOptions options{.observation_size = 3,
                               .num_actions = 4,
                               .hidden_units = 32,
                               .hidden_layers = 2};
  std::vector<float> parameters = MakeNetwork(options, 21).parameters().values;
  std::vector<Sample> samples = RandomSamples(options, 5, 8);
  // Loss weights other than 1 must scale their sample's gradient too.
  samples[1].policy_weight = 0.0f;
  samples[2].value_weight = 0.25f;
  samples[3].policy_weight = 0.5f;
  samples[3].value_weight = 0.0f;
  const std::vector<const Sample*> batch = Pointers(samples);

  LossGradient loss_gradient(options, /*value_loss_weight=*/0.5f);
  std::vector<float> gradient(parameters.size());
  loss_gradient.Compute(parameters, batch, absl::MakeSpan(gradient));

  constexpr float kStep = 1e-2f;
  int nonzero = 0;
  for (size_t i = 0; i < parameters.size(); ++i) {
    const float saved = parameters[i];
    parameters[i] = saved + kStep;
    const double up = loss_gradient.Compute(parameters, batch, {}).loss;
    parameters[i] = saved - kStep;
    const double down = loss_gradient.Compute(parameters, batch, {}).loss;
    parameters[i] = saved;
    const double numeric = (up - down) / (2.0 * kStep);
    EXPECT_NEAR(gradient[i], numeric, 1e-3 + 1e-2 * std::abs(numeric))
        << "parameter " << i;
    if (std::abs(numeric) > 1e-3) ++nonzero;
  }
  // Most parameters must matter, or the comparison proves little.
  EXPECT_GT(nonzero, static_cast<int>(parameters.size()) / 2);
}

TEST(LossGradientTest, LossTermsFollowTheirDefinitions) {
  const NetworkOptions options{.observation_size = 2,
                               .num_actions = 3,
                               .hidden_units = 4,
                               .hidden_layers = 1};
  PolicyValueNetwork network = MakeNetwork(options, 4);
  std::vector<Sample> samples = RandomSamples(options, 4, 2);
  samples[0].policy_weight = 0.0f;
  samples[1].value_weight = 0.5f;

  // Weighted sums over the batch size, not over the weights.
  double value_loss = 0.0, policy_loss = 0.0;
  for (const Sample& sample : samples) {
    float logits[3], value;
    network.Forward(sample.observation, 1, absl::MakeSpan(logits),
                    absl::MakeSpan(&value, 1));
    value_loss +=
        sample.value_weight * (value - sample.value) * (value - sample.value);
    double exp_sum = 0.0;
    for (float logit : logits) exp_sum += std::exp(logit);
    for (int a = 0; a < 3; ++a) {
      policy_loss -= sample.policy_weight * sample.policy[a] *
                     std::log(std::exp(logits[a]) / exp_sum);
    }
  }
  value_loss /= 4;
  policy_loss /= 4;

  LossGradient loss_gradient(options, /*value_loss_weight=*/0.25f);
  const LossTerms terms =
      loss_gradient.Compute(network.parameters().values, Pointers(samples), {});
  EXPECT_NEAR(terms.value_loss, value_loss, 1e-5);
  EXPECT_NEAR(terms.policy_loss, policy_loss, 1e-5);
  EXPECT_NEAR(terms.loss, 0.25 * value_loss + policy_loss, 1e-5);
}

// Playout-cap randomisation trains a cheap search's value but not its policy
// target: such a sample must not move the policy head at all, whatever its
// target, while its value still trains.
TEST(LossGradientTest, AWeightZeroPolicyLeavesThePolicyHeadAlone) {
  const NetworkOptions options{.observation_size = 3,
                               .num_actions = 4,
                               .hidden_units = 8,
                               .hidden_layers = 1};
  const std::vector<float> parameters =
      MakeNetwork(options, 5).parameters().values;
  LossGradient loss_gradient(options, /*value_loss_weight=*/0.5f);
  auto gradient_of = [&](const std::vector<Sample>& samples) {
    std::vector<float> gradient(parameters.size());
    loss_gradient.Compute(parameters, Pointers(samples),
                          absl::MakeSpan(gradient));
    return gradient;
  };
  const std::vector<Sample> two = RandomSamples(options, 2, 9);
  std::vector<Sample> cheap = two;
  cheap[1].policy_weight = 0.0f;
  std::vector<Sample> cheap_other_target = cheap;
  cheap_other_target[1].policy = {1.0f, 0.0f, 0.0f, 0.0f};
  const std::vector<Sample> alone = {two[0]};

  const std::vector<float> with_cheap = gradient_of(cheap);
  // Its policy target makes no difference anywhere.
  EXPECT_EQ(gradient_of(cheap_other_target), with_cheap);

  // The policy rows of the head (outputs 0..A-1, column-major) and their
  // biases get only the other sample's gradient, divided by the batch size
  // of 2; the value row still gets the cheap sample's.
  const std::vector<float> other_alone = gradient_of(alone);
  const std::vector<float> full = gradient_of(two);
  const Layout layout = Layout::For(options);
  const DenseLayer& head = layout.head();
  const int outputs = head.outputs;
  for (int i = 0; i < head.inputs; ++i) {
    for (int o = 0; o < options.num_actions; ++o) {
      const size_t k =
          head.weights_offset + static_cast<size_t>(i) * outputs + o;
      EXPECT_FLOAT_EQ(with_cheap[k], 0.5f * other_alone[k]) << i << "," << o;
    }
    const size_t value_row =
        head.weights_offset + static_cast<size_t>(i) * outputs + outputs - 1;
    EXPECT_EQ(with_cheap[value_row], full[value_row]) << i;
  }
  for (int o = 0; o < options.num_actions; ++o) {
    EXPECT_FLOAT_EQ(with_cheap[head.bias_offset + o],
                    0.5f * other_alone[head.bias_offset + o]);
  }
}

// The mean divides by the batch size, not by the sum of the weights.
TEST(LossGradientTest, HalvingEveryWeightHalvesTheLoss) {
  const NetworkOptions options{.observation_size = 2,
                               .num_actions = 3,
                               .hidden_units = 4,
                               .hidden_layers = 1};
  const std::vector<float> parameters =
      MakeNetwork(options, 6).parameters().values;
  LossGradient loss_gradient(options, /*value_loss_weight=*/0.5f);
  std::vector<Sample> samples = RandomSamples(options, 3, 4);
  const LossTerms ones =
      loss_gradient.Compute(parameters, Pointers(samples), {});
  for (Sample& sample : samples) {
    sample.policy_weight = 0.5f;
    sample.value_weight = 0.5f;
  }
  const LossTerms halves =
      loss_gradient.Compute(parameters, Pointers(samples), {});
  EXPECT_FLOAT_EQ(halves.policy_loss, 0.5f * ones.policy_loss);
  EXPECT_FLOAT_EQ(halves.value_loss, 0.5f * ones.value_loss);
}

}  // namespace
}  // namespace ponder
