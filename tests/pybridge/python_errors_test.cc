// What the bridge makes of classes that break the contract
// (broken_envs.py): an error naming the class, the call and the Python
// exception, never a crash; and an environment that failed stays failed,
// its snapshots carrying the error to the environment that restores them.
#include <memory>
#include <string>
#include <vector>

#include "envs/registry.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "pybridge/python_environment.h"

namespace ponder {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::string Broken(const std::string& class_name) {
  return std::string("python:") + PONDER_PYBRIDGE_TEST_DIR +
         "/broken_envs.py:" + class_name;
}

absl::StatusOr<std::unique_ptr<Environment>> Make(const std::string& name) {
  RegisterPythonEnvironments();
  return MakeEnvironment({name, {}});
}

std::unique_ptr<Environment> MakeOrNull(const std::string& name) {
  absl::StatusOr<std::unique_ptr<Environment>> env = Make(name);
  EXPECT_TRUE(env.ok()) << env.status();
  return env.ok() ? std::move(*env) : nullptr;
}

TEST(PythonErrorsTest, AnExceptionInStepNamesTheCallTheTypeAndThePlace) {
  std::unique_ptr<Environment> env = MakeOrNull(Broken("RaisesInStep"));
  ASSERT_NE(env, nullptr);
  env->Reset(1);
  absl::Status failure;
  for (int t = 0; t < 400 && failure.ok(); ++t) {
    absl::StatusOr<StepResult> step = env->Step(t % 2);
    failure = step.status();
    if (step.ok() && (step->terminated || step->truncated)) env->Reset(t);
  }
  EXPECT_EQ(failure.code(), absl::StatusCode::kUnknown);
  EXPECT_THAT(failure.message(),
              AllOf(HasSubstr(Broken("RaisesInStep")), HasSubstr(": step("),
                    HasSubstr("raised RuntimeError: the pole broke at step "
                              "300"),
                    HasSubstr("broken_envs.py:")));
  // Failed for good: a reset does not clear it, every call returns it.
  env->Reset(2);
  EXPECT_EQ(env->Step(0).status(), failure);
  EXPECT_EQ(env->ResetTo({0, 0, 0, 0}), failure);
}

TEST(PythonErrorsTest, AFailedResetIsReportedByTheNextStepAndSnapshot) {
  std::unique_ptr<Environment> env = MakeOrNull(Broken("RaisesInReset"));
  std::unique_ptr<Environment> model = MakeOrNull(Broken("RaisesInReset"));
  ASSERT_NE(model, nullptr);
  env->Reset(9);
  const absl::Status failure = env->Step(0).status();
  EXPECT_THAT(failure.message(),
              HasSubstr("reset(seed=9) raised ValueError: no episode for "
                        "seed 9"));
  // The search's model learns of it from the snapshot of the real world.
  EXPECT_EQ(model->Restore(env->Save()), failure);
  EXPECT_EQ(model->Step(0).status(), failure);
}

TEST(PythonErrorsTest, SnapshotMethodsThatRaiseAreNamed) {
  std::unique_ptr<Environment> gets = MakeOrNull(Broken("RaisesInGetState"));
  gets->Reset(1);
  const Snapshot failed = gets->Save();
  EXPECT_THAT(gets->Step(0).status().message(),
              HasSubstr("get_state() raised KeyError: 'state'"));

  std::unique_ptr<Environment> sets = MakeOrNull(Broken("RaisesInSetState"));
  sets->Reset(1);
  EXPECT_THAT(sets->Restore(sets->Save()).message(),
              HasSubstr("set_state(state) raised TypeError: cannot set"));
}

TEST(PythonErrorsTest, MalformedReturnsAreInvalidArguments) {
  for (const auto& [name, expected] :
       std::vector<std::pair<std::string, std::string>>{
           {"StepReturnsFour",
            "not (obs, reward, terminated, truncated, info)"},
           {"StepReturnsShortObservation", "observation_space.shape is (4,)"},
           {"StepReturnsTextReward", "with a number as reward"}}) {
    SCOPED_TRACE(name);
    std::unique_ptr<Environment> env = MakeOrNull(Broken(name));
    ASSERT_NE(env, nullptr);
    env->Reset(1);
    absl::Status status = env->Step(1).status();
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(status.message(),
                AllOf(HasSubstr("step(1) returned"), HasSubstr(expected)));
  }
}

TEST(PythonErrorsTest, ClassesThatCannotBeUsedAreRefusedWhenMade) {
  for (const auto& [name, expected] :
       std::vector<std::pair<std::string, std::string>>{
           {Broken("RaisesInInit"),
            "RaisesInInit() raised OSError: no display"},
           {Broken("NoTimeLimit"), "declares no time limit"},
           {Broken("OnlyGetState"), "get_state() but no set_state(state)"},
           {Broken("TwoDimensional"),
            "observation_space.shape must have one dimension (got (2, 2))"},
           {Broken("Missing"), "has no Missing"},
           {std::string("python:") + PONDER_PYBRIDGE_TEST_DIR +
                "/no_such_file.py:Env",
            "no Python file"},
           {"python:no_such_module_anywhere:Env", "raised ModuleNotFoundError"},
           {"python:cartpole", "expected python:FILE.py:CLASS"}}) {
    SCOPED_TRACE(name);
    absl::StatusOr<std::unique_ptr<Environment>> env = Make(name);
    EXPECT_THAT(env.status().message(),
                AllOf(HasSubstr(name), HasSubstr(expected)));
    EXPECT_EQ(DescribeEnvironment({name, {}}).status(), env.status());
  }
}

// Faults that raise nothing reach Ponder as they are, for `ponder
// check-env` to find: the bridge neither clamps an observation, nor
// reseeds a reset, nor completes a state.
TEST(PythonErrorsTest, SilentFaultsPassThroughUnmasked) {
  RegisterPythonEnvironments();
  std::unique_ptr<Environment> wide = MakeOrNull(Broken("OutOfBounds"));
  const EnvSpec spec = *DescribeEnvironment({Broken("OutOfBounds"), {}});
  wide->Reset(1);
  ASSERT_TRUE(wide->Step(1).ok());
  EXPECT_FALSE(spec.observation_bounds[0].Contains(wide->Observation()[0]));

  std::unique_ptr<Environment> random =
      MakeOrNull(Broken("NondeterministicReset"));
  random->Reset(1);
  const std::vector<double> first = random->Observation();
  random->Reset(1);
  EXPECT_NE(random->Observation(), first);

  std::unique_ptr<Environment> forgetful =
      MakeOrNull(Broken("ForgetfulSetState"));
  forgetful->Reset(1);
  const Snapshot start = forgetful->Save();
  ASSERT_TRUE(forgetful->Step(1).ok());
  ASSERT_TRUE(forgetful->Step(1).ok());
  const std::vector<double> after_two = forgetful->Observation();
  ASSERT_TRUE(forgetful->Restore(start).ok());
  ASSERT_TRUE(forgetful->Step(1).ok());
  ASSERT_TRUE(forgetful->Step(1).ok());
  EXPECT_NE(forgetful->Observation(), after_two);
}

TEST(PythonErrorsTest, OptionsAreCheckedAsTheBuiltInsAre) {
  RegisterPythonEnvironments();
  const std::string name = Broken("NoTimeLimit");
  EXPECT_EQ(
      DescribeEnvironment({name, {{"time_limit", "50"}}})->max_episode_steps,
      50);
  EXPECT_EQ(
      DescribeEnvironment({Broken("GymnasiumSpec"), {}})->max_episode_steps,
      321);
  EXPECT_THAT(
      DescribeEnvironment({name, {{"time_limit", "0"}}}).status().message(),
      HasSubstr("time_limit='0'"));
  EXPECT_THAT(
      DescribeEnvironment({name, {{"reward", "classic"}}}).status().message(),
      HasSubstr("has no option 'reward'"));
}

}  // namespace
}  // namespace ponder
