// Per-episode diagnostics of the search's targets, and Monte Carlo targets.
#include "actor/episode_targets.h"

#include <cmath>
#include <limits>
#include <vector>

#include "gtest/gtest.h"

namespace ponder {
namespace {

// Three steps of MountainCar's paper reward ending at the goal.
std::vector<StepRecord> GoalEpisode() {
  std::vector<StepRecord> steps(3);
  const double rewards[] = {-0.005, -0.005, 1.0};
  const float values[] = {0.9f, 1.0f, 0.5f};
  for (int t = 0; t < 3; ++t) {
    steps[t].reward = rewards[t];
    steps[t].sample.value = values[t];
    steps[t].sample.policy = {0.5f, 0.5f, 0.0f};
  }
  return steps;
}

TEST(EpisodeTargetsTest, DiagnosesValuesAgainstTheReturnsToGo) {
  const EpisodeDiagnostics d = DiagnoseEpisode(GoalEpisode());
  // Returns to go: 0.99, 0.995, 1.0.
  const double errors[] = {0.9 - 0.99, 1.0 - 0.995, 0.5 - 1.0};
  EXPECT_NEAR(d.value_bias, (errors[0] + errors[1] + errors[2]) / 3, 1e-6);
  EXPECT_NEAR(
      d.value_abs_error,
      (std::abs(errors[0]) + std::abs(errors[1]) + std::abs(errors[2])) / 3,
      1e-6);
  EXPECT_NEAR(d.policy_entropy, std::log(2.0), 1e-6);
  EXPECT_EQ(DiagnoseEpisode({}).value_bias, 0.0);
}

TEST(EpisodeTargetsTest, ReturnTargetsAreTheUndiscountedReturnsToGo) {
  std::vector<StepRecord> steps = GoalEpisode();
  UseReturnsAsValueTargets(&steps);
  EXPECT_FLOAT_EQ(steps[0].sample.value, 0.99f);
  EXPECT_FLOAT_EQ(steps[1].sample.value, 0.995f);
  EXPECT_FLOAT_EQ(steps[2].sample.value, 1.0f);
  EXPECT_FLOAT_EQ(steps[0].sample.policy[0], 0.5f);  // policies untouched
}

TEST(EpisodeTargetsTest, ClampsValuesIntoTheBoundAndCountsThem) {
  std::vector<StepRecord> steps = GoalEpisode();  // values 0.9, 1.0, 0.5
  steps[0].sample.value = 3e38f;  // the second's 1.0 lies above 0.95 too
  steps[2].sample.value = -7.0f;
  EXPECT_EQ(ClampValueTargets({-2.0, 0.95}, &steps), 3);
  EXPECT_FLOAT_EQ(steps[0].sample.value, 0.95f);
  EXPECT_FLOAT_EQ(steps[1].sample.value, 0.95f);
  EXPECT_EQ(steps[2].sample.value, -2.0f);
  // Already inside: nothing moves.
  steps[1].sample.value = 0.5f;
  EXPECT_EQ(ClampValueTargets({-2.0, 1.0}, &steps), 0);
  EXPECT_FLOAT_EQ(steps[1].sample.value, 0.5f);
  EXPECT_FLOAT_EQ(steps[0].sample.value, 0.95f);
}

TEST(EpisodeTargetsTest, AClampedValueNeverLiesOutsideTheBound) {
  // 0.1 and -0.1 are not floats: the nearest floats lie outside the bound
  // on one side, and the clamp must land inside.
  std::vector<StepRecord> steps(2);
  steps[0].sample.value = 5.0f;
  steps[1].sample.value = -5.0f;
  const Interval bounds = {-0.1, 0.1};
  EXPECT_EQ(ClampValueTargets(bounds, &steps), 2);
  EXPECT_TRUE(bounds.Contains(steps[0].sample.value));
  EXPECT_TRUE(bounds.Contains(steps[1].sample.value));
  EXPECT_NEAR(steps[0].sample.value, 0.1, 1e-7);
  EXPECT_NEAR(steps[1].sample.value, -0.1, 1e-7);
}

TEST(EpisodeTargetsTest, ANaNValueIsLeftForTheLearnerToRefuse) {
  std::vector<StepRecord> steps(1);
  steps[0].sample.value = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(ClampValueTargets({-1.0, 1.0}, &steps), 0);
  EXPECT_TRUE(std::isnan(steps[0].sample.value));
}

}  // namespace
}  // namespace ponder
