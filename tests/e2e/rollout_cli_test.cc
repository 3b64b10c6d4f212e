// `ponder rollout` as a user runs it: every line is JSON that matches the
// library's own trajectory bit for bit, and bad flags exit 2 naming the flag.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/file_util.h"
#include "common/json.h"
#include "envs/registry.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

struct Result {
  int exit_code = -1;
  std::vector<std::string> lines;  // stdout
  std::string error;               // stderr
};

Result RunRollout(const std::string& flags) {
  // CTest may run this binary's tests in parallel: one file pair per process.
  const std::string base =
      absl::StrCat(testing::TempDir(), "/rollout_", getpid());
  const std::string out = base + ".stdout";
  const std::string err = base + ".stderr";
  const std::string command =
      absl::StrCat(PONDER_BINARY, " rollout ", flags, " >", out, " 2>", err);
  Result result;
  const int status = std::system(command.c_str());
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::istringstream lines(ReadFile(out).value_or(""));
  for (std::string line; std::getline(lines, line);) {
    result.lines.push_back(line);
  }
  result.error = ReadFile(err).value_or("");
  return result;
}

// %.17g round-trips every double.
std::string Join(const std::vector<double>& values) {
  std::vector<std::string> text;
  for (double value : values) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.17g", value);
    text.push_back(buffer);
  }
  return absl::StrJoin(text, ",");
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void ExpectNumbers(const Json& array, const std::vector<double>& expected) {
  ASSERT_TRUE(array.is_array());
  ASSERT_EQ(array.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    ASSERT_TRUE(array[i].is_number());
    ASSERT_TRUE(SameBits(array[i].get<double>(), expected[i]))
        << DumpJson(array[i]) << " vs " << expected[i];
  }
}

// Checks one printed line against the library environment's current state.
void ExpectLine(const std::string& text, const Environment& env, int t,
                const int* action, const StepResult* step) {
  SCOPED_TRACE(text);
  absl::StatusOr<Json> line = ParseJson(text);
  ASSERT_TRUE(line.ok()) << line.status();
  EXPECT_EQ(JsonGet<int>(*line, "t").value(), t);
  ASSERT_EQ(line->contains("action"), action != nullptr);
  ASSERT_EQ(line->contains("reward"), step != nullptr);
  if (action != nullptr) {
    EXPECT_EQ(JsonGet<int>(*line, "action").value(), *action);
  }
  if (step != nullptr) {
    EXPECT_TRUE(
        SameBits(JsonGet<double>(*line, "reward").value(), step->reward));
  }
  EXPECT_EQ(JsonGet<bool>(*line, "terminated").value(),
            step != nullptr && step->terminated);
  EXPECT_EQ(JsonGet<bool>(*line, "truncated").value(),
            step != nullptr && step->truncated);
  ASSERT_TRUE(line->contains("obs"));
  ExpectNumbers((*line)["obs"], env.Observation());
  for (const NamedValue& value : env.Diagnostics()) {
    absl::StatusOr<double> printed = JsonGet<double>(*line, value.name);
    ASSERT_TRUE(printed.ok()) << printed.status();
    EXPECT_TRUE(SameBits(*printed, value.value)) << value.name;
  }
}

// Runs the tool and the library side by side from the same start.
void ExpectMatchesLibrary(const std::string& name, const std::string& start,
                          const std::vector<int>& actions,
                          Environment* library) {
  const Result result = RunRollout(absl::StrCat(
      "--env=", name, " ", start, " --actions=", absl::StrJoin(actions, ",")));
  ASSERT_EQ(result.exit_code, 0) << result.error;
  ASSERT_FALSE(result.lines.empty());
  ExpectLine(result.lines[0], *library, 0, nullptr, nullptr);
  size_t applied = 0;
  for (int action : actions) {
    absl::StatusOr<StepResult> step = library->Step(action);
    ASSERT_TRUE(step.ok()) << step.status();
    ++applied;
    ASSERT_LT(applied, result.lines.size());
    ExpectLine(result.lines[applied], *library, applied, &action, &*step);
    if (step->terminated || step->truncated) break;
  }
  EXPECT_EQ(result.lines.size(), applied + 1);
}

class RolloutCliTest : public testing::TestWithParam<std::string> {};

TEST_P(RolloutCliTest, SeededRolloutMatchesTheLibrary) {
  absl::StatusOr<std::unique_ptr<Environment>> env =
      MakeEnvironment({GetParam(), {}});
  ASSERT_TRUE(env.ok()) << env.status();
  std::mt19937_64 rng(11);
  std::vector<int> actions(25);
  for (int& action : actions) action = rng() % (*env)->num_actions();
  (*env)->Reset(42);
  ExpectMatchesLibrary(GetParam(), "--seed=42", actions, env->get());
}

TEST_P(RolloutCliTest, GivenInitialStateMatchesTheLibrary) {
  absl::StatusOr<std::unique_ptr<Environment>> env =
      MakeEnvironment({GetParam(), {}});
  ASSERT_TRUE(env.ok()) << env.status();
  // A reachable start: the state after some seeded reset. CartPole and
  // MountainCar observe their state; acrobot's diagnostics report it, and
  // racecar's initial state is the ball position, which its diagnostics
  // report.
  (*env)->Reset(9);
  std::vector<double> state = (*env)->Observation();
  if (GetParam() == "racecar" || GetParam() == "acrobot") {
    state.clear();
    for (const NamedValue& value : (*env)->Diagnostics()) {
      if (GetParam() == "acrobot" || value.name == "ball_x" ||
          value.name == "ball_y") {
        state.push_back(value.value);
      }
    }
  }
  ASSERT_TRUE((*env)->ResetTo(state).ok());
  ExpectMatchesLibrary(GetParam(), "--init_state=" + Join(state),
                       {0, 1, 1, 0, 1}, env->get());
}

INSTANTIATE_TEST_SUITE_P(AllEnvironments, RolloutCliTest,
                         testing::ValuesIn(EnvironmentNames()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

TEST(RolloutCliOptionsTest, OptionsReachTheEnvironment) {
  absl::StatusOr<std::unique_ptr<Environment>> env = MakeEnvironment(
      {"mountaincar", {{"reward", "classic"}, {"time_limit", "30"}}});
  ASSERT_TRUE(env.ok()) << env.status();
  (*env)->Reset(3);
  // More actions than the time limit: the tool stops at truncation.
  ExpectMatchesLibrary("mountaincar",
                       "--seed=3 --reward=classic --time_limit=30",
                       std::vector<int>(40, 2), env->get());
  const Result result =
      RunRollout("--env=mountaincar --seed=3 --time_limit=30 --actions=" +
                 absl::StrJoin(std::vector<int>(40, 2), ","));
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.lines.size(), 31u);
  EXPECT_THAT(result.error, HasSubstr("10 remaining action(s) not applied"));
}

TEST(RolloutCliOptionsTest, CartPoleDefaultsToTheV0TimeLimit) {
  const Result result =
      RunRollout("--env=cartpole --init_state=0,0,0,0 --actions=" +
                 absl::StrJoin(std::vector<int>(300, 1), ","));
  ASSERT_EQ(result.exit_code, 0) << result.error;
  // Pushing right only: the pole falls long before 200 steps.
  ASSERT_GT(result.lines.size(), 1u);
  absl::StatusOr<Json> last = ParseJson(result.lines.back());
  ASSERT_TRUE(last.ok());
  EXPECT_TRUE(JsonGet<bool>(*last, "terminated").value());
}

struct BadFlags {
  const char* flags;
  const char* named;  // what the message must mention
};

TEST(RolloutCliBadFlagsTest, ExitTwoNamingTheFlag) {
  const BadFlags cases[] = {
      {"--env=pendulum", "--env"},
      {"--env=", "--env"},
      {"--env=cartpole --actions=0,1,x", "--actions"},
      {"--env=cartpole --actions=0,,1", "--actions"},
      {"--env=cartpole --actions=0,2", "--actions"},
      {"--env=cartpole --actions=-1", "--actions"},
      {"--env=cartpole --init_state=0,0,0", "--init_state"},
      {"--env=cartpole --init_state=0,0,zero,0", "--init_state"},
      {"--env=cartpole --init_state=0,0,nan,0", "--init_state"},
      {"--env=cartpole --init_state=0,0,0,0 --seed=3", "--seed"},
      {"--env=cartpole --time_limit=0", "time_limit"},
      {"--env=cartpole --reward=classic", "reward"},
      {"--env=mountaincar --reward=sparse", "reward"},
      {"--env=cartpole --bogus=1", "--bogus"},
  };
  for (const BadFlags& bad : cases) {
    const Result result = RunRollout(bad.flags);
    EXPECT_EQ(result.exit_code, 2) << bad.flags;
    EXPECT_THAT(result.error, HasSubstr(bad.named)) << bad.flags;
    EXPECT_TRUE(result.lines.empty()) << bad.flags;
  }
  // Values that do not parse as the flag's type are refused by Abseil's
  // parser, which exits 1.
  const Result result = RunRollout("--env=cartpole --seed=-4");
  EXPECT_NE(result.exit_code, 0);
  EXPECT_THAT(result.error, HasSubstr("seed"));
  EXPECT_TRUE(result.lines.empty());
}

}  // namespace
}  // namespace ponder
