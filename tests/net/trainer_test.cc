#include "net/trainer.h"

#include <cmath>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/net/test_util.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

constexpr NetworkOptions kSmall{.observation_size = 3,
                                .num_actions = 4,
                                .hidden_units = 16,
                                .hidden_layers = 2};

TEST(TrainerOptionsTest, DefaultsAreValidAndBadValuesAreNamed) {
  EXPECT_TRUE(TrainerOptions().Validate().ok());
  TrainerOptions bad;
  bad.adam_beta2 = 1.0f;
  EXPECT_THAT(bad.Validate().message(), HasSubstr("adam_beta2"));
  bad = TrainerOptions();
  bad.learning_rate = -1.0f;
  EXPECT_THAT(bad.Validate().message(), HasSubstr("learning_rate"));

  PolicyValueNetwork network = MakeNetwork(kSmall, 1);
  Trainer trainer(bad, &network);
  const std::vector<Sample> samples = RandomSamples(kSmall, 2, 1);
  EXPECT_EQ(trainer.Update(Pointers(samples)).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(TrainerTest, FitsASmallFixedDataset) {
  PolicyValueNetwork network = MakeNetwork(kSmall, 3);
  Trainer trainer(TrainerOptions(), &network);
  const std::vector<Sample> samples =
      RandomSamples(kSmall, 16, 5, /*one_hot=*/true);
  const std::vector<const Sample*> batch = Pointers(samples);
  absl::StatusOr<UpdateReport> first = trainer.Evaluate(batch);
  ASSERT_TRUE(first.ok());
  for (int step = 0; step < 1500; ++step) ASSERT_TRUE(trainer.Update(batch).ok());
  absl::StatusOr<UpdateReport> last = trainer.Evaluate(batch);
  ASSERT_TRUE(last.ok());
  // One-hot targets and free values: the loss can approach zero.
  EXPECT_LT(last->loss, 0.05f) << "started at " << first->loss;
  EXPECT_LT(last->loss, 0.05f * first->loss);
  EXPECT_EQ(trainer.steps(), 1500);
  EXPECT_EQ(network.parameters().version, 1500u);
}

std::vector<std::vector<float>> Trajectory(uint64_t seed, int steps) {
  PolicyValueNetwork network = MakeNetwork(kSmall, seed);
  Trainer trainer(TrainerOptions(), &network);
  std::vector<std::vector<float>> trajectory;
  for (int step = 0; step < steps; ++step) {
    const std::vector<Sample> samples = RandomSamples(kSmall, 16, step);
    absl::StatusOr<UpdateReport> report = trainer.Update(Pointers(samples));
    EXPECT_TRUE(report.ok()) << report.status();
    trajectory.push_back(network.parameters().values);
    trajectory.back().push_back(report->loss);
  }
  return trajectory;
}

TEST(TrainerTest, SameSeedSameTrajectoryDifferentSeedDifferent) {
  const auto a = Trajectory(9, 20);
  EXPECT_EQ(a, Trajectory(9, 20));
  EXPECT_NE(a, Trajectory(10, 20));
}

TEST(TrainerTest, InvalidBatchesChangeNothing) {
  PolicyValueNetwork network = MakeNetwork(kSmall, 1);
  Trainer trainer(TrainerOptions(), &network);
  const uint64_t hash = network.parameters().ContentHash();
  const std::vector<Sample> good = RandomSamples(kSmall, 3, 2);

  struct Case {
    const char* what;
    void (*spoil)(Sample&);
    const char* message;
  };
  const Case cases[] = {
      {"short observation", [](Sample& s) { s.observation.pop_back(); },
       "observation values"},
      {"long policy", [](Sample& s) { s.policy.push_back(0.0f); },
       "policy entries"},
      {"NaN value", [](Sample& s) { s.value = std::nanf(""); }, "non-finite"},
      {"infinite observation", [](Sample& s) { s.observation[0] = INFINITY; },
       "non-finite"},
      {"negative policy", [](Sample& s) { s.policy[1] = -0.5f; }, "negative"},
      {"NaN policy weight", [](Sample& s) { s.policy_weight = std::nanf(""); },
       "loss weights"},
      {"value weight above 1", [](Sample& s) { s.value_weight = 1.5f; },
       "loss weights"},
      {"negative value weight", [](Sample& s) { s.value_weight = -0.1f; },
       "loss weights"},
  };
  for (const Case& c : cases) {
    std::vector<Sample> samples = good;
    c.spoil(samples[2]);
    absl::StatusOr<UpdateReport> report = trainer.Update(Pointers(samples));
    EXPECT_EQ(report.status().code(), absl::StatusCode::kInvalidArgument)
        << c.what;
    EXPECT_THAT(report.status().message(), HasSubstr("sample 2")) << c.what;
    EXPECT_THAT(report.status().message(), HasSubstr(c.message)) << c.what;
  }
  EXPECT_FALSE(trainer.Update({}).ok());
  const Sample* null_sample[] = {nullptr};
  EXPECT_FALSE(trainer.Update(null_sample).ok());
  EXPECT_EQ(network.parameters().ContentHash(), hash);
  EXPECT_EQ(network.parameters().version, 0u);
  EXPECT_EQ(trainer.steps(), 0);
}

// The first Adam step computed independently in double, TensorFlow 1 style:
// g clipped to the global norm, m = (1-b1) g, v = (1-b2) g^2,
// theta -= lr sqrt(1-b2)/(1-b1) * m / (sqrt(v) + eps).
std::vector<double> ReferenceFirstStep(const PolicyValueNetwork& network,
                                       const std::vector<const Sample*>& batch,
                                       const TrainerOptions& options,
                                       double* norm) {
  LossGradient loss_gradient(network.options(), options.value_loss_weight);
  std::vector<float> gradient(network.parameter_count());
  loss_gradient.Compute(network.parameters().values, batch,
                        absl::MakeSpan(gradient));
  double squares = 0.0;
  for (float g : gradient) squares += static_cast<double>(g) * g;
  *norm = std::sqrt(squares);
  const double clip = options.max_global_norm /
                      std::max<double>(*norm, options.max_global_norm);
  const double b1 = options.adam_beta1, b2 = options.adam_beta2;
  const double step_size = options.learning_rate * std::sqrt(1 - b2) / (1 - b1);
  std::vector<double> theta(gradient.size());
  for (size_t i = 0; i < gradient.size(); ++i) {
    const double g = gradient[i] * clip;
    const double m = (1 - b1) * g, v = (1 - b2) * g * g;
    theta[i] = network.parameters().values[i] -
               step_size * m / (std::sqrt(v) + options.adam_epsilon);
  }
  return theta;
}

// A finite sample can still overflow float arithmetic (a value target of
// 3e38 squares to infinity): that step is skipped, not an error, and leaves
// parameters and Adam state exactly as they were.
TEST(TrainerTest, SkipsAStepWhoseLossIsNotFinite) {
  PolicyValueNetwork network = MakeNetwork(kSmall, 4);
  PolicyValueNetwork twin = MakeNetwork(kSmall, 4);
  Trainer trainer(TrainerOptions(), &network);
  Trainer fresh(TrainerOptions(), &twin);
  const uint64_t hash = network.parameters().ContentHash();
  std::vector<Sample> huge = RandomSamples(kSmall, 8, 2);
  huge[3].value = 3e38f;
  for (const std::vector<float>& observation :
       {std::vector<float>{3e38f, -3e38f, 3e38f}}) {
    std::vector<Sample> wide = RandomSamples(kSmall, 8, 2);
    wide[5].observation = observation;
    absl::StatusOr<UpdateReport> report = trainer.Update(Pointers(wide));
    ASSERT_TRUE(report.ok()) << report.status();
    EXPECT_TRUE(report->skipped);
  }
  absl::StatusOr<UpdateReport> report = trainer.Update(Pointers(huge));
  ASSERT_TRUE(report.ok()) << report.status();
  EXPECT_TRUE(report->skipped);
  EXPECT_FALSE(std::isfinite(report->loss));
  EXPECT_EQ(network.parameters().ContentHash(), hash);
  EXPECT_EQ(network.parameters().version, 0u);
  EXPECT_EQ(trainer.steps(), 0);
  // The next good step is the one a fresh trainer takes: Adam's moments and
  // step count were not touched either.
  const std::vector<Sample> good = RandomSamples(kSmall, 8, 3);
  absl::StatusOr<UpdateReport> after = trainer.Update(Pointers(good));
  ASSERT_TRUE(after.ok());
  EXPECT_FALSE(after->skipped);
  ASSERT_TRUE(fresh.Update(Pointers(good)).ok());
  EXPECT_EQ(network.parameters().ContentHash(),
            twin.parameters().ContentHash());
}

// With a large epsilon Adam's update is proportional to the gradient, so the
// clipping factor shows directly in the parameters.
TEST(TrainerTest, ClipsTheGlobalNormOnlyAboveTheThreshold) {
  TrainerOptions options;
  options.adam_epsilon = 1.0f;
  for (const float value_scale : {0.0f, 100.0f}) {
    PolicyValueNetwork network = MakeNetwork(kSmall, 4);
    std::vector<Sample> samples = RandomSamples(kSmall, 8, 6);
    // Value targets near the network's output give a small gradient; large
    // ones a norm far above 2.
    for (Sample& sample : samples) sample.value *= value_scale;
    const std::vector<const Sample*> batch = Pointers(samples);
    double norm;
    const std::vector<double> expected =
        ReferenceFirstStep(network, batch, options, &norm);
    if (value_scale > 0) {
      EXPECT_GT(norm, 10 * options.max_global_norm);
    } else {
      EXPECT_LT(norm, options.max_global_norm);
    }
    Trainer trainer(options, &network);
    absl::StatusOr<UpdateReport> report = trainer.Update(batch);
    ASSERT_TRUE(report.ok());
    EXPECT_NEAR(report->gradient_norm, norm, 1e-4 * norm);
    for (size_t i = 0; i < expected.size(); ++i) {
      ASSERT_NEAR(network.parameters().values[i], expected[i], 1e-7)
          << "parameter " << i << " at value scale " << value_scale;
    }
  }
}

}  // namespace
}  // namespace ponder
