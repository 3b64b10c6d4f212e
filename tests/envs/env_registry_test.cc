// DescribeEnvironment tells, without building anything, what MakeEnvironment
// would build: the same sizes and time limit for every registered
// environment, and the same error for options it refuses.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "envs/registry.h"
#include "gtest/gtest.h"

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

TEST(DescribeEnvironmentTest, KnowsTheDocumentedDefaults) {
  EXPECT_EQ(*DescribeEnvironment({"cartpole", {}}), (EnvSpec{4, 2, 200}));
  EXPECT_EQ(*DescribeEnvironment({"mountaincar", {}}), (EnvSpec{2, 3, 200}));
  EXPECT_EQ(*DescribeEnvironment({"racecar", {}}), (EnvSpec{2, 9, 20}));
  EXPECT_EQ(*DescribeEnvironment({"racecar", {{"episode", "upstream"}}}),
            (EnvSpec{2, 9, 21}));
}

TEST(DescribeEnvironmentTest, UnknownNameIsTheRegistrysError) {
  absl::StatusOr<EnvSpec> spec = DescribeEnvironment({"pong", {}});
  EXPECT_EQ(spec.status(), MakeEnvironment({"pong", {}}).status());
  EXPECT_EQ(spec.status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace ponder
