// Bad input to the registry and to environments returns a clear error and
// leaves the environment as it was.
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "envs/registry.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

std::unique_ptr<Environment> Make(const EnvConfig& config) {
  absl::StatusOr<std::unique_ptr<Environment>> env = MakeEnvironment(config);
  EXPECT_TRUE(env.ok()) << config.Canonical() << ": " << env.status();
  return env.ok() ? std::move(*env) : nullptr;
}

absl::Status MakeStatus(const EnvConfig& config) {
  return MakeEnvironment(config).status();
}

class EnvBadInputTest : public testing::TestWithParam<std::string> {};

TEST_P(EnvBadInputTest, ActionOutOfRangeLeavesStateUnchanged) {
  std::unique_ptr<Environment> env = Make({GetParam(), {}});
  ASSERT_NE(env, nullptr);
  env->Reset(5);
  ASSERT_TRUE(env->Step(0).ok());
  const std::vector<double> before = env->Save().values();
  for (int action : {-1, env->num_actions(), 1 << 30}) {
    absl::StatusOr<StepResult> step = env->Step(action);
    EXPECT_EQ(step.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(step.status().message(), HasSubstr(std::to_string(action)));
    EXPECT_EQ(env->Save().values(), before);
    EXPECT_EQ(env->elapsed_steps(), 1);
  }
}

TEST_P(EnvBadInputTest, ForeignSnapshotsAreRefused) {
  std::unique_ptr<Environment> env = Make({GetParam(), {}});
  ASSERT_NE(env, nullptr);
  env->Reset(5);
  const std::vector<double> before = env->Save().values();
  std::vector<Snapshot> foreign = {Snapshot()};
  for (const std::string& other : EnvironmentNames()) {
    if (other == GetParam()) continue;
    std::unique_ptr<Environment> other_env = Make({other, {}});
    ASSERT_NE(other_env, nullptr);
    other_env->Reset(5);
    foreign.push_back(other_env->Save());
  }
  std::unique_ptr<Environment> other_limit =
      Make({GetParam(), {{"time_limit", "7"}}});
  ASSERT_NE(other_limit, nullptr);
  other_limit->Reset(5);
  foreign.push_back(other_limit->Save());
  for (const Snapshot& snapshot : foreign) {
    absl::Status status = env->Restore(snapshot);
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(status.message(), HasSubstr("snapshot"));
    EXPECT_EQ(env->Save().values(), before);
  }
}

TEST_P(EnvBadInputTest, MalformedSnapshotIsRefused) {
  std::unique_ptr<Environment> env = Make({GetParam(), {}});
  ASSERT_NE(env, nullptr);
  env->Reset(5);
  const Snapshot good = env->Save();
  std::vector<double> shorter = good.values();
  shorter.pop_back();
  std::vector<double> longer = good.values();
  longer.push_back(0.0);
  for (const std::vector<double>& values : {shorter, longer}) {
    EXPECT_EQ(env->Restore(Snapshot(good.owner(), values)).code(),
              absl::StatusCode::kInvalidArgument);
  }
  EXPECT_EQ(env->Save().values(), good.values());
}

TEST_P(EnvBadInputTest, WrongSizedInitialStateIsRefused) {
  std::unique_ptr<Environment> env = Make({GetParam(), {}});
  ASSERT_NE(env, nullptr);
  env->Reset(5);
  const std::vector<double> before = env->Save().values();
  for (size_t size : {0, 9}) {
    const std::vector<double> state(size, 0.0);
    absl::Status status = env->ResetTo(state);
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(status.message(), HasSubstr(std::to_string(size)));
    EXPECT_EQ(env->Save().values(), before);
  }
}

TEST_P(EnvBadInputTest, StepAfterTruncationFails) {
  std::unique_ptr<Environment> env = Make({GetParam(), {{"time_limit", "1"}}});
  ASSERT_NE(env, nullptr);
  env->Reset(5);
  absl::StatusOr<StepResult> step = env->Step(0);
  ASSERT_TRUE(step.ok()) << step.status();
  EXPECT_TRUE(step->truncated || step->terminated);
  EXPECT_EQ(env->Step(0).status().code(),
            absl::StatusCode::kFailedPrecondition);
  // A fresh reset starts a new episode.
  env->Reset(6);
  EXPECT_TRUE(env->Step(0).ok());
}

TEST_P(EnvBadInputTest, BadOptionValuesAreRefusedByName) {
  for (const char* value : {"0", "-5", "abc", "", "1000001", "12x"}) {
    absl::Status status = MakeStatus({GetParam(), {{"time_limit", value}}});
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << value;
    EXPECT_THAT(status.message(), HasSubstr("time_limit"));
  }
  absl::Status status = MakeStatus({GetParam(), {{"colour", "red"}}});
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("colour"));
  EXPECT_THAT(status.message(), HasSubstr("time_limit"));  // the valid ones
}

INSTANTIATE_TEST_SUITE_P(AllEnvironments, EnvBadInputTest,
                         testing::ValuesIn(EnvironmentNames()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

TEST(RegistryTest, UnknownNameListsKnownOnes) {
  absl::Status status = MakeStatus({"pendulum", {}});
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("pendulum"));
  for (const std::string& name : EnvironmentNames()) {
    EXPECT_THAT(status.message(), HasSubstr(name));
  }
}

TEST(RegistryTest, OptionsOfOtherEnvironmentsAreRefused) {
  absl::Status status = MakeStatus({"cartpole", {{"reward", "classic"}}});
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("reward"));
  status = MakeStatus({"mountaincar", {{"episode", "paper"}}});
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("episode"));
}

TEST(RegistryTest, BadChoiceIsRefusedWithTheChoices) {
  absl::Status status = MakeStatus({"mountaincar", {{"reward", "sparse"}}});
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("sparse"));
  EXPECT_THAT(status.message(), HasSubstr("paper"));
  EXPECT_THAT(status.message(), HasSubstr("classic"));
}

TEST(RegistryTest, DefaultsResolveToTheSameSnapshotOwner) {
  const std::vector<std::pair<EnvConfig, EnvConfig>> same = {
      {{"cartpole", {}}, {"cartpole", {{"time_limit", "200"}}}},
      {{"mountaincar", {}},
       {"mountaincar", {{"reward", "paper"}, {"time_limit", "200"}}}},
  };
  for (const auto& [implicit, explicit_config] : same) {
    std::unique_ptr<Environment> a = Make(implicit);
    std::unique_ptr<Environment> b = Make(explicit_config);
    ASSERT_TRUE(a != nullptr && b != nullptr);
    a->Reset(1);
    EXPECT_TRUE(b->Restore(a->Save()).ok()) << explicit_config.Canonical();
  }
  std::unique_ptr<Environment> paper = Make({"mountaincar", {}});
  std::unique_ptr<Environment> classic =
      Make({"mountaincar", {{"reward", "classic"}}});
  ASSERT_TRUE(paper != nullptr && classic != nullptr);
  paper->Reset(1);
  EXPECT_EQ(classic->Restore(paper->Save()).code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(ClassicControlTest, NonFiniteInitialStateIsRefused) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::unique_ptr<Environment> cartpole = Make({"cartpole", {}});
  std::unique_ptr<Environment> mountaincar = Make({"mountaincar", {}});
  ASSERT_TRUE(cartpole != nullptr && mountaincar != nullptr);
  EXPECT_EQ(cartpole->ResetTo({0.0, nan, 0.0, 0.0}).code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(mountaincar->ResetTo({-inf, 0.0}).code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_TRUE(mountaincar->ResetTo({-0.5, 0.0}).ok());
}

TEST(ClassicControlTest, StepAfterTerminationFails) {
  std::unique_ptr<Environment> env = Make({"cartpole", {}});
  ASSERT_NE(env, nullptr);
  // Pole already past 12 degrees: the first step terminates.
  ASSERT_TRUE(env->ResetTo({0.0, 0.0, 0.3, 0.0}).ok());
  absl::StatusOr<StepResult> step = env->Step(1);
  ASSERT_TRUE(step.ok());
  EXPECT_TRUE(step->terminated);
  EXPECT_FALSE(step->truncated);
  EXPECT_EQ(env->Step(1).status().code(),
            absl::StatusCode::kFailedPrecondition);
}

TEST(ClassicControlTest, MountainCarPaperRewardPaysOnlyAtTheGoal) {
  std::unique_ptr<Environment> env = Make({"mountaincar", {}});
  ASSERT_NE(env, nullptr);
  ASSERT_TRUE(env->ResetTo({0.3, 0.0}).ok());
  absl::StatusOr<StepResult> step = env->Step(2);
  ASSERT_TRUE(step.ok());
  EXPECT_FALSE(step->terminated);
  EXPECT_EQ(step->reward, -0.005);
  ASSERT_TRUE(env->ResetTo({0.49, 0.05}).ok());
  step = env->Step(2);
  ASSERT_TRUE(step.ok());
  EXPECT_TRUE(step->terminated);
  EXPECT_EQ(step->reward, 1.0);
}

TEST(ClassicControlTest, ResetDrawsFromTheDocumentedRanges) {
  std::unique_ptr<Environment> cartpole = Make({"cartpole", {}});
  std::unique_ptr<Environment> mountaincar = Make({"mountaincar", {}});
  ASSERT_TRUE(cartpole != nullptr && mountaincar != nullptr);
  for (uint64_t seed = 0; seed < 200; ++seed) {
    cartpole->Reset(seed);
    for (double value : cartpole->Observation()) {
      EXPECT_GE(value, -0.05);
      EXPECT_LE(value, 0.05);
    }
    mountaincar->Reset(seed);
    const std::vector<double> obs = mountaincar->Observation();
    EXPECT_GE(obs[0], -0.6);
    EXPECT_LE(obs[0], -0.4);
    EXPECT_EQ(obs[1], 0.0);
  }
  cartpole->Reset(1);
  const std::vector<double> first = cartpole->Observation();
  cartpole->Reset(2);
  EXPECT_NE(cartpole->Observation(), first);
}

}  // namespace
}  // namespace ponder
