// The pure-Python CartPole (cartpole_env.py) through the bridge is the
// built-in CartPole bit for bit: the same description, the same episodes
// from the same seeds, the same replays from restored snapshots, with
// snapshots by get_state/set_state and by copy.deepcopy alike.
#include "pybridge/python_environment.h"

#include <bit>
#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "envs/registry.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using Options = std::map<std::string, std::string>;

const std::string kCartPole =
    std::string("python:") + PONDER_PYBRIDGE_TEST_DIR + "/cartpole_env.py:";

std::unique_ptr<Environment> Make(const EnvConfig& config) {
  RegisterPythonEnvironments();
  absl::StatusOr<std::unique_ptr<Environment>> env = MakeEnvironment(config);
  EXPECT_TRUE(env.ok()) << env.status();
  return env.ok() ? std::move(*env) : nullptr;
}

// Everything an environment tells after a step, as bits.
std::vector<uint64_t> Bits(const Environment& env, const StepResult& step) {
  std::vector<uint64_t> bits;
  for (double value : env.Observation()) {
    bits.push_back(std::bit_cast<uint64_t>(value));
  }
  bits.push_back(std::bit_cast<uint64_t>(step.reward));
  bits.push_back(step.terminated);
  bits.push_back(step.truncated);
  bits.push_back(env.elapsed_steps());
  return bits;
}

class PythonCartPoleTest : public testing::TestWithParam<const char*> {
 protected:
  std::string Name() const { return kCartPole + GetParam(); }
};

TEST_P(PythonCartPoleTest, DescribesItselfAsTheBuiltIn) {
  RegisterPythonEnvironments();
  for (const Options& options : {Options{}, Options{{"time_limit", "500"}}}) {
    absl::StatusOr<EnvSpec> python = DescribeEnvironment({Name(), options});
    ASSERT_TRUE(python.ok()) << python.status();
    EXPECT_EQ(*python, *DescribeEnvironment({"cartpole", options}));
  }
}

TEST_P(PythonCartPoleTest, PlaysTheBuiltInsEpisodesBitForBit) {
  std::unique_ptr<Environment> python = Make({Name(), {}});
  std::unique_ptr<Environment> builtin = Make({"cartpole", {}});
  ASSERT_NE(python, nullptr);
  std::mt19937_64 rng(7);
  int steps = 0;
  for (uint64_t seed = 0; seed < 60; ++seed) {
    SCOPED_TRACE(seed);
    python->Reset(seed);
    builtin->Reset(seed);
    ASSERT_EQ(python->Observation(), builtin->Observation());
    // Random actions end episodes within tens of steps; a balancing
    // policy with some noise also reaches the time limit.
    const bool balance = seed % 3 != 0;
    for (bool done = false; !done; ++steps) {
      const std::vector<double> obs = builtin->Observation();
      const bool noise = rng() % 10 == 0;
      const int action = balance && !noise ? (obs[2] + obs[3] > 0 ? 1 : 0)
                                           : static_cast<int>(rng() % 2);
      absl::StatusOr<StepResult> a = python->Step(action);
      absl::StatusOr<StepResult> b = builtin->Step(action);
      ASSERT_TRUE(a.ok()) << a.status();
      ASSERT_EQ(Bits(*python, *a), Bits(*builtin, *b)) << "step " << steps;
      done = b->terminated || b->truncated;
    }
  }
  EXPECT_GT(steps, 5000);
}

TEST_P(PythonCartPoleTest, ReplaysFromRestoredSnapshotsAsTheBuiltInDoes) {
  std::unique_ptr<Environment> python = Make({Name(), {}});
  std::unique_ptr<Environment> model = Make({Name(), {}});
  std::unique_ptr<Environment> builtin = Make({"cartpole", {}});
  ASSERT_NE(python, nullptr);
  std::mt19937_64 rng(3);
  python->Reset(11);
  builtin->Reset(11);
  for (int trial = 0; trial < 40; ++trial) {
    SCOPED_TRACE(trial);
    const Snapshot saved = python->Save();
    const Snapshot saved_builtin = builtin->Save();
    // A search's model restores another environment's snapshots.
    for (int replay = 0; replay < 2; ++replay) {
      ASSERT_TRUE(model->Restore(saved).ok());
      ASSERT_TRUE(builtin->Restore(saved_builtin).ok());
      ASSERT_EQ(model->Observation(), builtin->Observation());
      ASSERT_EQ(model->elapsed_steps(), builtin->elapsed_steps());
      std::mt19937_64 actions(trial);
      for (int depth = 0; depth < 6; ++depth) {
        const int action = static_cast<int>(actions() % 2);
        absl::StatusOr<StepResult> a = model->Step(action);
        absl::StatusOr<StepResult> b = builtin->Step(action);
        ASSERT_EQ(a.ok(), b.ok());
        if (!b.ok()) break;
        ASSERT_EQ(Bits(*model, *a), Bits(*builtin, *b));
        if (b->terminated) break;
      }
    }
    ASSERT_TRUE(builtin->Restore(saved_builtin).ok());
    const int action = static_cast<int>(rng() % 2);
    absl::StatusOr<StepResult> a = python->Step(action);
    absl::StatusOr<StepResult> b = builtin->Step(action);
    ASSERT_TRUE(a.ok());
    ASSERT_EQ(Bits(*python, *a), Bits(*builtin, *b));
    if (b->terminated) {
      python->Reset(12 + trial);
      builtin->Reset(12 + trial);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Snapshots, PythonCartPoleTest,
                         testing::Values("CartPole", "DeepCopiedCartPole"));

TEST(PythonEnvironmentTest, KnowsItsNameLimitAndSnapshotOwner) {
  std::unique_ptr<Environment> env =
      Make({kCartPole + "CartPole", {{"time_limit", "3"}}});
  ASSERT_NE(env, nullptr);
  EXPECT_EQ(env->name(), kCartPole + "CartPole");
  EXPECT_EQ(env->time_limit(), 3);
  env->Reset(1);
  for (int t = 1; t <= 3; ++t) {
    absl::StatusOr<StepResult> step = env->Step(1);
    ASSERT_TRUE(step.ok()) << step.status();
    EXPECT_EQ(step->truncated, t == 3);
  }
  EXPECT_EQ(env->Step(1).status().code(),
            absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(env->Step(2).status().code(),
            absl::StatusCode::kFailedPrecondition);
  // Other options, another class or a built-in: another owner.
  for (const EnvConfig& other :
       {EnvConfig{kCartPole + "CartPole", {}},
        EnvConfig{kCartPole + "DeepCopiedCartPole", {{"time_limit", "3"}}},
        EnvConfig{"cartpole", {{"time_limit", "3"}}}}) {
    std::unique_ptr<Environment> them = Make(other);
    them->Reset(1);
    EXPECT_EQ(env->Restore(them->Save()).code(),
              absl::StatusCode::kInvalidArgument)
        << other.Canonical();
  }
}

TEST(PythonEnvironmentTest, StartsFromAGivenStateThroughResetTo) {
  std::unique_ptr<Environment> python = Make({kCartPole + "CartPole", {}});
  std::unique_ptr<Environment> builtin = Make({"cartpole", {}});
  const std::vector<double> state = {0.01, -0.2, 0.03, 0.1};
  ASSERT_TRUE(python->ResetTo(state).ok());
  ASSERT_TRUE(builtin->ResetTo(state).ok());
  EXPECT_EQ(python->Observation(), state);
  EXPECT_EQ(python->Step(0)->reward, 1.0);
  ASSERT_TRUE(builtin->Step(0).ok());
  EXPECT_EQ(python->Observation(), builtin->Observation());
  EXPECT_EQ(python->ResetTo({0.0, NAN, 0.0, 0.0}).code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(PythonEnvironmentTest, ImportsAModuleFromSysPath) {
  // Loading a file puts its folder on sys.path; its modules are then found
  // by name, as PYTHONPATH's are.
  ASSERT_NE(Make({kCartPole + "CartPole", {}}), nullptr);
  std::unique_ptr<Environment> env = Make({"python:cartpole_env:CartPole", {}});
  ASSERT_NE(env, nullptr);
  env->Reset(5);
  std::unique_ptr<Environment> builtin = Make({"cartpole", {}});
  builtin->Reset(5);
  EXPECT_EQ(env->Observation(), builtin->Observation());
}

TEST(PythonEnvironmentTest, SnapshotsCountTheirState) {
  std::unique_ptr<Environment> env = Make({kCartPole + "CartPole", {}});
  env->Reset(1);
  const Snapshot snapshot = env->Save();
  ASSERT_NE(snapshot.payload(), nullptr);
  // The pickled tuple of four floats, the observation and the bookkeeping.
  EXPECT_GT(snapshot.MemoryBytes(), sizeof(Snapshot) + 4 * sizeof(double));
  EXPECT_LT(snapshot.MemoryBytes(), 1024u);
}

}  // namespace
}  // namespace ponder
