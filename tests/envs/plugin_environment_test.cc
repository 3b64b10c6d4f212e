// Environments from C plugins (envs/plugin_environment.h): the example
// Catch behaves as documented, the CartPole plugin is the built-in CartPole
// bit for bit, and a library's hash is its file's.
#include "envs/plugin_environment.h"

#include <bit>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "absl/strings/str_format.h"
#include "common/checksum.h"
#include "common/file_util.h"
#include "envs/registry.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

const std::string kCatch = "plugin:" PONDER_EXAMPLES_DIR "/catch.so";
const std::string kCartPole = "plugin:" PONDER_EXAMPLES_DIR "/cartpole.so";

std::unique_ptr<Environment> MakeOrDie(const EnvConfig& config) {
  absl::StatusOr<std::unique_ptr<Environment>> env = MakeEnvironment(config);
  EXPECT_TRUE(env.ok()) << env.status();
  return env.ok() ? std::move(*env) : nullptr;
}

// The cells of a Catch observation that hold a 1.
std::vector<int> Lit(const Environment& env) {
  std::vector<int> lit;
  const std::vector<double> observation = env.Observation();
  for (size_t i = 0; i < observation.size(); ++i) {
    if (observation[i] == 1.0) lit.push_back(static_cast<int>(i));
  }
  return lit;
}

TEST(PluginEnvironmentTest, CatchIsDescribedAsDocumented) {
  absl::StatusOr<EnvSpec> spec = DescribeEnvironment({kCatch, {}});
  ASSERT_TRUE(spec.ok()) << spec.status();
  EXPECT_EQ(spec->observation_size, 50);
  EXPECT_EQ(spec->num_actions, 3);
  EXPECT_EQ(spec->max_episode_steps, 10);
  EXPECT_EQ(spec->reward, (Interval{-1.0, 1.0}));
  ASSERT_EQ(spec->observation_bounds.size(), 50u);
  EXPECT_EQ(spec->observation_bounds[17], (Interval{0.0, 1.0}));

  absl::StatusOr<EnvSpec> small = DescribeEnvironment(
      {kCatch, {{"options", "rows=4,columns=3"}, {"time_limit", "7"}}});
  ASSERT_TRUE(small.ok()) << small.status();
  EXPECT_EQ(small->observation_size, 12);
  EXPECT_EQ(small->max_episode_steps, 7);
}

TEST(PluginEnvironmentTest, CatchBallFallsOntoThePaddleOrMissesIt) {
  std::unique_ptr<Environment> env = MakeOrDie({kCatch, {}});
  ASSERT_NE(env, nullptr);
  EXPECT_EQ(env->name(), kCatch);
  // Ball in row 0, column 4; paddle in the bottom row's middle (column 2).
  ASSERT_TRUE(env->ResetTo({0, 4, 2}).ok());
  EXPECT_EQ(Lit(*env), (std::vector<int>{4, 47}));
  double total = 0.0;
  for (int step = 1; step <= 9; ++step) {
    absl::StatusOr<StepResult> result = env->Step(2);  // right
    ASSERT_TRUE(result.ok()) << result.status();
    total += result->reward;
    EXPECT_EQ(result->terminated, step == 9);
    EXPECT_FALSE(result->truncated);
  }
  EXPECT_EQ(total, 1.0);  // caught: the paddle stops at column 4
  EXPECT_EQ(Lit(*env), (std::vector<int>{49}));
  const std::vector<NamedValue> diagnostics = env->Diagnostics();
  ASSERT_EQ(diagnostics.size(), 3u);
  EXPECT_EQ(diagnostics[0].name, "ball_row");
  EXPECT_EQ(diagnostics[0].value, 9.0);
  EXPECT_EQ(diagnostics[2].name, "paddle_column");
  EXPECT_EQ(diagnostics[2].value, 4.0);

  ASSERT_TRUE(env->ResetTo({0, 0, 2}).ok());
  for (int step = 1; step <= 9; ++step) {
    absl::StatusOr<StepResult> result = env->Step(2);
    ASSERT_TRUE(result.ok()) << result.status();
    EXPECT_EQ(result->reward, step == 9 ? -1.0 : 0.0);  // missed
  }
  EXPECT_TRUE(absl::IsFailedPrecondition(env->Step(1).status()));
}

TEST(PluginEnvironmentTest, CatchRefusesBadOptionsStatesAndActions) {
  absl::StatusOr<std::unique_ptr<Environment>> bad =
      MakeEnvironment({kCatch, {{"options", "rows=1"}}});
  EXPECT_TRUE(absl::IsInvalidArgument(bad.status()));
  EXPECT_THAT(bad.status().message(), HasSubstr("create(\"rows=1\")"));
  EXPECT_THAT(bad.status().message(), HasSubstr("rows=1: expected 2 to 64"));
  EXPECT_THAT(
      MakeEnvironment({kCatch, {{"reward", "paper"}}}).status().message(),
      HasSubstr("no option 'reward'"));
  EXPECT_THAT(MakeEnvironment({"plugin:", {}}).status().message(),
              HasSubstr("needs the path"));

  std::unique_ptr<Environment> env = MakeOrDie({kCatch, {}});
  ASSERT_NE(env, nullptr);
  EXPECT_THAT(env->ResetTo({0, 9, 2}).message(),
              HasSubstr("outside the 10 x 5 grid"));
  EXPECT_THAT(env->ResetTo({0, 1}).message(), HasSubstr("needs 3 values"));
  env->Reset(3);
  EXPECT_TRUE(absl::IsInvalidArgument(env->Step(3).status()));
  EXPECT_TRUE(env->Step(1).ok());
}

// Another instance, other options or another library refuse the snapshot.
TEST(PluginEnvironmentTest, SnapshotsBelongToTheirPluginAndOptions) {
  std::unique_ptr<Environment> env = MakeOrDie({kCatch, {}});
  std::unique_ptr<Environment> twin = MakeOrDie({kCatch, {}});
  std::unique_ptr<Environment> other =
      MakeOrDie({kCatch, {{"options", "columns=5"}}});
  std::unique_ptr<Environment> cartpole = MakeOrDie({kCartPole, {}});
  ASSERT_TRUE(env && twin && other && cartpole);
  env->Reset(5);
  ASSERT_TRUE(env->Step(0).ok());
  const Snapshot snapshot = env->Save();
  EXPECT_GT(snapshot.MemoryBytes(), sizeof(Snapshot));
  ASSERT_TRUE(twin->Restore(snapshot).ok());
  EXPECT_EQ(twin->Observation(), env->Observation());
  EXPECT_EQ(twin->elapsed_steps(), 1);
  EXPECT_TRUE(absl::IsInvalidArgument(other->Restore(snapshot)));
  EXPECT_TRUE(absl::IsInvalidArgument(cartpole->Restore(snapshot)));
  EXPECT_TRUE(absl::IsInvalidArgument(twin->Restore(Snapshot())));
}

bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::bit_cast<uint64_t>(a[i]) != std::bit_cast<uint64_t>(b[i])) {
      return false;
    }
  }
  return true;
}

// The plugin goes through the ABI, the built-in does not: the same seeds
// and actions must give the same bits, reset by seed or to a state, with
// the time limit applied by Ponder for both.
TEST(PluginEnvironmentTest, CartPolePluginIsTheBuiltInBitForBit) {
  for (const char* limit : {"200", "500"}) {
    std::unique_ptr<Environment> plugin =
        MakeOrDie({kCartPole, {{"time_limit", limit}}});
    std::unique_ptr<Environment> builtin =
        MakeOrDie({"cartpole", {{"time_limit", limit}}});
    ASSERT_TRUE(plugin && builtin);
    std::mt19937_64 rng(7);
    int64_t steps = 0;
    for (uint64_t seed = 1; seed <= 60; ++seed) {
      if (seed % 2 == 0) {
        plugin->Reset(seed);
        builtin->Reset(seed);
      } else {
        const std::vector<double> state = {0.01 * seed, -0.02, 0.03, -0.001};
        ASSERT_TRUE(plugin->ResetTo(state).ok());
        ASSERT_TRUE(builtin->ResetTo(state).ok());
      }
      ASSERT_TRUE(SameBits(plugin->Observation(), builtin->Observation()))
          << "seed " << seed;
      while (true) {
        const int action = static_cast<int>(rng() % 2);
        absl::StatusOr<StepResult> a = plugin->Step(action);
        absl::StatusOr<StepResult> b = builtin->Step(action);
        ASSERT_TRUE(a.ok() && b.ok()) << a.status() << b.status();
        ++steps;
        ASSERT_TRUE(SameBits(plugin->Observation(), builtin->Observation()))
            << "seed " << seed << ", step " << plugin->elapsed_steps();
        ASSERT_EQ(a->reward, b->reward);
        ASSERT_EQ(a->terminated, b->terminated);
        ASSERT_EQ(a->truncated, b->truncated);
        if (a->terminated || a->truncated) break;
      }
    }
    EXPECT_GT(steps, 1000);
  }
}

TEST(PluginEnvironmentTest, FileHashIsTheLibraryFilesChecksum) {
  absl::StatusOr<std::string> bytes = ReadFile(PONDER_EXAMPLES_DIR "/catch.so");
  ASSERT_TRUE(bytes.ok()) << bytes.status();
  absl::StatusOr<std::string> hash = EnvironmentFileHash({kCatch, {}});
  ASSERT_TRUE(hash.ok()) << hash.status();
  EXPECT_EQ(*hash, absl::StrFormat("%016x", Checksum64(*bytes)));
  // Another build of the same source has another hash.
  absl::StatusOr<std::string> variant = EnvironmentFileHash(
      {"plugin:" PONDER_TEST_PLUGIN_DIR "/catch_variant.so", {}});
  ASSERT_TRUE(variant.ok()) << variant.status();
  EXPECT_NE(*variant, *hash);
  absl::StatusOr<std::string> builtin = EnvironmentFileHash({"cartpole", {}});
  ASSERT_TRUE(builtin.ok());
  EXPECT_EQ(*builtin, "");
}

}  // namespace
}  // namespace ponder
