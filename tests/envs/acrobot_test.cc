// Acrobot's reset, observation, bounds and rewards as the registry builds it
// (its dynamics are checked against gym in classic_parity_test.cc).
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "envs/registry.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

std::unique_ptr<Environment> MakeAcrobotFor(const EnvConfig& config) {
  absl::StatusOr<std::unique_ptr<Environment>> env = MakeEnvironment(config);
  EXPECT_TRUE(env.ok()) << env.status();
  return env.ok() ? std::move(*env) : nullptr;
}

std::vector<double> State(const Environment& env) {
  std::vector<double> state;
  for (const NamedValue& value : env.Diagnostics()) {
    state.push_back(value.value);
  }
  return state;
}

TEST(AcrobotTest, DescribesGymsSpaces) {
  absl::StatusOr<EnvSpec> spec = DescribeEnvironment({"acrobot", {}});
  ASSERT_TRUE(spec.ok()) << spec.status();
  EXPECT_EQ(spec->observation_size, 6);
  EXPECT_EQ(spec->num_actions, 3);
  EXPECT_EQ(spec->max_episode_steps, 500);
  ASSERT_EQ(spec->observation_bounds.size(), 6u);
  EXPECT_EQ(spec->observation_bounds[0], (Interval{-1.0, 1.0}));
  // float32(4 pi) and float32(9 pi), as gym's Box holds them.
  EXPECT_EQ(spec->observation_bounds[4].high,
            static_cast<double>(static_cast<float>(4 * M_PI)));
  EXPECT_EQ(spec->observation_bounds[5].low,
            -static_cast<double>(static_cast<float>(9 * M_PI)));
  EXPECT_EQ(spec->reward, (Interval{-1.0, 0.0}));
  EXPECT_EQ(DescribeEnvironment({"acrobot", {{"time_limit", "100"}}})
                ->max_episode_steps,
            100);
}

TEST(AcrobotTest, ResetDrawsFloat32StatesNearRestDeterministically) {
  std::unique_ptr<Environment> env = MakeAcrobotFor({"acrobot", {}});
  ASSERT_NE(env, nullptr);
  env->Reset(7);
  const std::vector<double> first = State(*env);
  ASSERT_EQ(first.size(), 4u);
  for (double value : first) {
    EXPECT_GE(value, -0.1);
    EXPECT_LT(value, 0.1);
    EXPECT_EQ(value, static_cast<double>(static_cast<float>(value)));
  }
  env->Reset(7);
  EXPECT_EQ(State(*env), first);
  env->Reset(8);
  EXPECT_NE(State(*env), first);
}

TEST(AcrobotTest, ObservesCosinesSinesAndVelocitiesInFloat32) {
  std::unique_ptr<Environment> env = MakeAcrobotFor({"acrobot", {}});
  ASSERT_NE(env, nullptr);
  ASSERT_TRUE(env->ResetTo({0.5, -1.0, 0.25, 2.0}).ok());
  const std::vector<double> obs = env->Observation();
  ASSERT_EQ(obs.size(), 6u);
  EXPECT_EQ(obs[0], static_cast<float>(std::cos(0.5)));
  EXPECT_EQ(obs[1], static_cast<float>(std::sin(0.5)));
  EXPECT_EQ(obs[2], static_cast<float>(std::cos(-1.0)));
  EXPECT_EQ(obs[3], static_cast<float>(std::sin(-1.0)));
  EXPECT_EQ(obs[4], 0.25);
  EXPECT_EQ(obs[5], 2.0);
}

// Random play stays inside the declared bounds, pays -1 a step and 0 on the
// step that swings the tip up, and truncates at the time limit.
TEST(AcrobotTest, RandomPlayStaysInBoundsAndPaysAsGym) {
  const EnvConfig config{"acrobot", {{"time_limit", "300"}}};
  const EnvSpec spec = *DescribeEnvironment(config);
  std::unique_ptr<Environment> env = MakeAcrobotFor(config);
  ASSERT_NE(env, nullptr);
  std::mt19937_64 rng(1);
  int terminated = 0, truncated = 0;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    env->Reset(seed);
    for (int t = 1;; ++t) {
      // Pumping energy into link 1 (as the reference's even episodes do)
      // reaches the goal; every other step is random.
      const double dtheta1 = State(*env)[2];
      const int action = seed % 2 == 0
                             ? (std::abs(dtheta1) < 0.05 ? 1
                                : dtheta1 > 0          ? 0
                                                       : 2)
                             : static_cast<int>(rng() % 3);
      absl::StatusOr<StepResult> step = env->Step(action);
      ASSERT_TRUE(step.ok()) << step.status();
      const std::vector<double> obs = env->Observation();
      for (size_t i = 0; i < obs.size(); ++i) {
        ASSERT_TRUE(spec.observation_bounds[i].Contains(obs[i])) << i;
      }
      ASSERT_EQ(step->reward, step->terminated ? 0.0 : -1.0);
      if (step->terminated || step->truncated) {
        terminated += step->terminated;
        truncated += step->truncated;
        if (step->truncated) {
          ASSERT_EQ(t, 300);
        }
        break;
      }
    }
  }
  EXPECT_GT(terminated, 0);
  EXPECT_GT(truncated, 0);
}

}  // namespace
}  // namespace ponder
