// Every way a plugin can misbehave is an error naming the plugin and what it
// did, never a crash (envs/plugin_library.h, envs/plugin_environment.h): the
// faulty_*.so plugins are tests/envs/plugins/faulty.c with one fault each.
#include <memory>
#include <string>

#include "common/file_util.h"
#include "envs/registry.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

EnvConfig Faulty(const std::string& fault) {
  return {
      absl::StrCat("plugin:" PONDER_TEST_PLUGIN_DIR "/faulty_", fault, ".so"),
      {}};
}

std::string MakeError(const EnvConfig& config) {
  absl::StatusOr<std::unique_ptr<Environment>> env = MakeEnvironment(config);
  EXPECT_FALSE(env.ok());
  // Describing fails the same way.
  EXPECT_EQ(DescribeEnvironment(config).status(), env.status());
  return std::string(env.status().message());
}

std::unique_ptr<Environment> MakeOrDie(const EnvConfig& config) {
  absl::StatusOr<std::unique_ptr<Environment>> env = MakeEnvironment(config);
  EXPECT_TRUE(env.ok()) << env.status();
  return env.ok() ? std::move(*env) : nullptr;
}

TEST(PluginLoaderTest, TheFaultlessCounterWorks) {
  std::unique_ptr<Environment> env = MakeOrDie(Faulty("ok"));
  ASSERT_NE(env, nullptr);
  env->Reset(1);
  for (int i = 1; i <= 5; ++i) {
    absl::StatusOr<StepResult> step = env->Step(0);
    ASSERT_TRUE(step.ok()) << step.status();
    EXPECT_EQ(step->terminated, i == 5);
  }
  EXPECT_EQ(env->Observation(), std::vector<double>{5.0});
  // No reset_to: refused, not called.
  EXPECT_THAT(env->ResetTo({1.0}).message(), HasSubstr("reset_to is NULL"));
}

TEST(PluginLoaderTest, LibrariesThatDoNotLoadAreNamed) {
  const std::string dir = ::testing::TempDir();
  EXPECT_THAT(MakeError({"plugin:" + dir + "/absent.so", {}}),
              HasSubstr("absent.so"));
  ASSERT_TRUE(WriteFileAtomically(dir + "/text.so", "not a library").ok());
  EXPECT_THAT(MakeError({"plugin:" + dir + "/text.so", {}}),
              HasSubstr("dlopen failed"));
  EXPECT_THAT(MakeError(Faulty("no_entry")),
              HasSubstr("exports no function ponder_env_plugin"));
  EXPECT_THAT(MakeError(Faulty("abi_version")),
              HasSubstr("built for plugin ABI version 99; this Ponder loads "
                        "version 1"));
  EXPECT_THAT(MakeError(Faulty("no_step")),
              HasSubstr("its function table leaves step NULL"));
}

TEST(PluginLoaderTest, BadDescriptionsAndCreationsAreNamed) {
  EXPECT_THAT(MakeError(Faulty("create")),
              HasSubstr("create(\"\") returned no environment: no, not with "
                        "''"));
  EXPECT_THAT(MakeError(Faulty("observation_size")),
              HasSubstr("describe: observation_size 0 is not in [1, "));
  EXPECT_THAT(MakeError(Faulty("reward_range")),
              HasSubstr("describe: the reward range [0, inf]"));
}

TEST(PluginLoaderTest, FailedCallsBecomeErrorsOfTheNextStep) {
  std::unique_ptr<Environment> env = MakeOrDie(Faulty("reset"));
  ASSERT_NE(env, nullptr);
  env->Reset(4);  // cannot say it failed
  EXPECT_THAT(env->Step(0).status().message(),
              HasSubstr("reset(seed=4): the reset broke"));
  // A snapshot of the failed state restores to its error.
  std::unique_ptr<Environment> twin = MakeOrDie(Faulty("reset"));
  ASSERT_NE(twin, nullptr);
  EXPECT_THAT(twin->Restore(env->Save()).message(),
              HasSubstr("the reset broke"));

  env = MakeOrDie(Faulty("step"));
  ASSERT_NE(env, nullptr);
  env->Reset(1);
  absl::Status step = env->Step(0).status();
  EXPECT_THAT(step.message(), HasSubstr("step: the step broke at 0 (code 42)"));
  EXPECT_EQ(env->Step(0).status(), step);  // until a reset clears it
}

TEST(PluginLoaderTest, ValuesOutsideTheDeclaredOnesAreRefused) {
  std::unique_ptr<Environment> env = MakeOrDie(Faulty("nan"));
  ASSERT_NE(env, nullptr);
  env->Reset(1);
  ASSERT_TRUE(env->Step(0).ok());
  EXPECT_THAT(env->Step(0).status().message(),
              HasSubstr("observe after step: observation value 0 is NaN"));
  env->Reset(1);  // clears the failure
  EXPECT_TRUE(env->Step(0).ok());

  env = MakeOrDie(Faulty("reward"));
  ASSERT_NE(env, nullptr);
  env->Reset(1);
  EXPECT_THAT(env->Step(0).status().message(),
              HasSubstr("reward 2 is outside the declared range [0, 1]"));

  env = MakeOrDie(Faulty("terminated"));
  ASSERT_NE(env, nullptr);
  env->Reset(1);
  EXPECT_THAT(env->Step(0).status().message(),
              HasSubstr("set terminated to 7 (0 or 1)"));

  env = MakeOrDie(Faulty("save_size"));
  ASSERT_NE(env, nullptr);
  env->Reset(1);
  const Snapshot snapshot = env->Save();
  EXPECT_THAT(
      env->Restore(snapshot).message(),
      HasSubstr("save: reports 257 bytes written into a buffer of 256"));
}

}  // namespace
}  // namespace ponder
