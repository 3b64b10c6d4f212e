// DescribeEnvironment tells, without building anything, what MakeEnvironment
// would build: the same sizes and time limit for every registered
// environment, and the same error for options it refuses.
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "envs/registry.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testing/outside_loader.h"

namespace ponder {
namespace {

using Options = std::map<std::string, std::string>;

void ExpectDescriptionMatches(const EnvConfig& config) {
  SCOPED_TRACE(config.Canonical());
  absl::StatusOr<EnvSpec> spec = DescribeEnvironment(config);
  absl::StatusOr<std::unique_ptr<Environment>> env = MakeEnvironment(config);
  ASSERT_EQ(spec.status(), env.status());
  if (!env.ok()) return;
  EXPECT_EQ(spec->observation_size, (*env)->observation_size());
  EXPECT_EQ(spec->num_actions, (*env)->num_actions());
  EXPECT_EQ(spec->max_episode_steps, (*env)->time_limit());
}

TEST(DescribeEnvironmentTest, MatchesTheBuiltEnvironmentForEveryOption) {
  const std::vector<Options> shared = {
      {},
      {{"time_limit", "1"}},
      {{"time_limit", "7"}},
      {{"time_limit", "500"}},
      {{"time_limit", "1000000"}},
      // Refused: out of range, not a number, not an option.
      {{"time_limit", "0"}},
      {{"time_limit", "soon"}},
      {{"gravity", "1"}}};
  const std::map<std::string, std::vector<Options>> own = {
      {"mountaincar",
       {{{"reward", "classic"}},
        {{"reward", "paper"}, {"time_limit", "300"}},
        {{"reward", "sparse"}}}},
      {"racecar",
       {{{"episode", "upstream"}},
        {{"episode", "paper"}, {"time_limit", "30"}},
        {{"episode", "upstream"}, {"time_limit", "30"}},
        {{"episode", "forever"}}}},
  };
  const std::vector<std::string> names = EnvironmentNames();
  ASSERT_FALSE(names.empty());
  for (const std::string& name : names) {
    for (const Options& options : shared)
      ExpectDescriptionMatches({name, options});
    if (auto it = own.find(name); it != own.end()) {
      for (const Options& options : it->second) {
        ExpectDescriptionMatches({name, options});
      }
    }
  }
}

// observation_size, num_actions, max_episode_steps.
std::vector<int> Sizes(const EnvConfig& config) {
  const EnvSpec spec = *DescribeEnvironment(config);
  return {spec.observation_size, spec.num_actions, spec.max_episode_steps};
}

TEST(DescribeEnvironmentTest, KnowsTheDocumentedDefaults) {
  EXPECT_EQ(Sizes({"cartpole", {}}), (std::vector<int>{4, 2, 200}));
  EXPECT_EQ(Sizes({"mountaincar", {}}), (std::vector<int>{2, 3, 200}));
  EXPECT_EQ(Sizes({"racecar", {}}), (std::vector<int>{2, 9, 20}));
  EXPECT_EQ(Sizes({"racecar", {{"episode", "upstream"}}}),
            (std::vector<int>{2, 9, 21}));
}

TEST(DescribeEnvironmentTest, KnowsTheOriginalsRanges) {
  const EnvSpec cartpole = *DescribeEnvironment({"cartpole", {}});
  ASSERT_EQ(cartpole.observation_bounds.size(), 4u);
  EXPECT_EQ(cartpole.observation_bounds[0], (Interval{-4.8, 4.8}));
  EXPECT_EQ(cartpole.observation_bounds[1], Interval());  // unbounded
  EXPECT_NEAR(cartpole.observation_bounds[2].high, 0.418879, 1e-6);
  EXPECT_EQ(cartpole.reward, (Interval{1.0, 1.0}));
  const EnvSpec mountaincar = *DescribeEnvironment({"mountaincar", {}});
  EXPECT_EQ(mountaincar.observation_bounds,
            (std::vector<Interval>{{-1.2, 0.6}, {-0.07, 0.07}}));
  EXPECT_EQ(mountaincar.reward, (Interval{-0.005, 1.0}));
  EXPECT_EQ(
      DescribeEnvironment({"mountaincar", {{"reward", "classic"}}})->reward,
      (Interval{-1.0, -1.0}));
  const EnvSpec racecar = *DescribeEnvironment({"racecar", {}});
  ASSERT_EQ(racecar.observation_bounds.size(), 2u);
  EXPECT_LT(racecar.reward.low, -1000.0);
  EXPECT_EQ(racecar.observation_bounds[0].high, -racecar.reward.low);
}

// Honest play stays inside the described ranges: random actions from several
// seeds, every observation before a step and every reward.
TEST(DescribeEnvironmentTest, PlayStaysInsideTheRanges) {
  for (const std::string& name : EnvironmentNames()) {
    SCOPED_TRACE(name);
    const EnvConfig config{name, {}};
    const EnvSpec spec = *DescribeEnvironment(config);
    std::unique_ptr<Environment> env = *MakeEnvironment(config);
    std::mt19937_64 rng(5);
    const int episodes = name == "racecar" ? 2 : 20;
    for (int episode = 0; episode < episodes; ++episode) {
      env->Reset(episode);
      for (bool done = false; !done;) {
        const std::vector<double> observation = env->Observation();
        for (int i = 0; i < spec.observation_size; ++i) {
          ASSERT_TRUE(spec.observation_bounds[i].Contains(observation[i]))
              << "observation " << i << " = " << observation[i];
        }
        absl::StatusOr<StepResult> step =
            env->Step(static_cast<int>(rng() % spec.num_actions));
        ASSERT_TRUE(step.ok()) << step.status();
        ASSERT_TRUE(spec.reward.Contains(step->reward)) << step->reward;
        done = step->terminated || step->truncated;
      }
    }
  }
}

TEST(DescribeEnvironmentTest, UnknownNameIsTheRegistrysError) {
  absl::StatusOr<EnvSpec> spec = DescribeEnvironment({"pong", {}});
  EXPECT_EQ(spec.status(), MakeEnvironment({"pong", {}}).status());
  EXPECT_EQ(spec.status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(EnvironmentsTest, EachRegistrationIsFoundByItsNameInNameOrder) {
  EXPECT_THAT(
      EnvironmentNames(),
      ::testing::ElementsAre("acrobot", "cartpole", "mountaincar", "racecar"));
  for (const EnvRegistration* environment : Environments()) {
    absl::StatusOr<const EnvRegistration*> found =
        FindEnvironment(environment->name);
    ASSERT_TRUE(found.ok()) << found.status();
    EXPECT_EQ(*found, environment);
    // A built environment is the one registered under its name.
    absl::StatusOr<std::unique_ptr<Environment>> env =
        MakeEnvironment({environment->name, {}});
    ASSERT_TRUE(env.ok()) << env.status();
    EXPECT_EQ((*env)->name(), environment->name);
  }
  EXPECT_EQ(FindEnvironment("pong").status().message(),
            "unknown environment 'pong' (known: acrobot, cartpole, "
            "mountaincar, racecar, plugin:PATH)");
  // Every plugin has the one registration of plugins, which is not listed.
  absl::StatusOr<const EnvRegistration*> plugin =
      FindEnvironment("plugin:./any.so");
  ASSERT_TRUE(plugin.ok()) << plugin.status();
  EXPECT_STREQ((*plugin)->name, "plugin");
  EXPECT_NE((*plugin)->file_hash, nullptr);
  for (const EnvRegistration* environment : Environments()) {
    EXPECT_NE(environment, *plugin);
    EXPECT_EQ(environment->file_hash, nullptr) << environment->name;
  }
}

// A loader makes and describes every name of its prefix, and only those;
// it never joins the built-ins' list.
TEST(EnvironmentsTest, ALoaderHandlesTheNamesOfItsPrefix) {
  RegisterEnvironmentLoader(&kOutsideLoader);
  RegisterEnvironmentLoader(&kOutsideLoader);  // once is enough
  EXPECT_EQ(*FindEnvironment("outside:a.so"), &kOutsideLoader);
  EXPECT_EQ(*FindEnvironment("outside:"), &kOutsideLoader);
  EXPECT_FALSE(FindEnvironment("outside").ok());
  EXPECT_FALSE(FindEnvironment("outsider:a.so").ok());
  EXPECT_EQ(FindEnvironment("pong").status().message(),
            "unknown environment 'pong' (known: acrobot, cartpole, "
            "mountaincar, racecar, plugin:PATH, outside:...)");
  EXPECT_THAT(
      EnvironmentNames(),
      ::testing::Not(::testing::Contains(::testing::HasSubstr("outside"))));
}

}  // namespace
}  // namespace ponder
