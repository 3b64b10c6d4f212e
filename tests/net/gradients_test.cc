#include "net/gradients.h"

#include <cmath>
#include <vector>

#include "gtest/gtest.h"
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
  const std::vector<Sample> samples = RandomSamples(options, 5, 8);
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
  const std::vector<Sample> samples = RandomSamples(options, 4, 2);

  double value_loss = 0.0, policy_loss = 0.0;
  for (const Sample& sample : samples) {
    float logits[3], value;
    network.Forward(sample.observation, 1, absl::MakeSpan(logits),
                    absl::MakeSpan(&value, 1));
    value_loss += (value - sample.value) * (value - sample.value);
    double exp_sum = 0.0;
    for (float logit : logits) exp_sum += std::exp(logit);
    for (int a = 0; a < 3; ++a) {
      policy_loss -= sample.policy[a] * std::log(std::exp(logits[a]) / exp_sum);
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

}  // namespace
}  // namespace ponder
