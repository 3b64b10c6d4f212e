// Python environments through the real binary: `ponder rollout` and
// `ponder run` on the pure-Python CartPole (tests/pybridge/) give the
// built-in CartPole's files byte for byte when both are priced alike;
// `ponder check-env` passes it and names each broken class's fault; a
// modeled budget is refused with a profile that does not price the
// environment and runs with one `ponder calibrate --env` measured; and a
// class that raises mid-run fails the run with an error naming the call and
// the exception, its files intact.
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/file_util.h"
#include "common/json.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "rundir/run_reader.h"
#include "tests/testing/ponder_process.h"

namespace ponder {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kDir = PONDER_PYBRIDGE_TEST_DIR;
const std::string kCartPole = "python:" + kDir + "/cartpole_env.py:CartPole";

std::string Broken(const std::string& class_name) {
  return "python:" + kDir + "/broken_envs.py:" + class_name;
}

// The settings of a short, deterministic run: one actor, sync, modeled.
std::vector<std::string> RunArgs(const std::string& env, const std::string& out,
                                 const std::string& profile) {
  return {"run",
          "--env=" + env,
          "--out=" + out,
          "--n_mcts=4",
          "--seed=3",
          "--budget_kind=modeled",
          "--cost_profile=" + profile,
          "--budget=0.5s"};
}

TEST(PythonEnvTest, RolloutPrintsTheBuiltInsLines) {
  const std::string dir = FreshDir("python_rollout");
  const std::vector<std::string> flags = {"--seed=4",
                                          "--actions=1,1,0,1,0,0,1"};
  std::vector<std::string> python = {"rollout", "--env=" + kCartPole};
  std::vector<std::string> builtin = {"rollout", "--env=cartpole"};
  python.insert(python.end(), flags.begin(), flags.end());
  builtin.insert(builtin.end(), flags.begin(), flags.end());
  const PonderResult a = RunPonder(python, dir);
  const PonderResult b = RunPonder(builtin, dir);
  EXPECT_EQ(a.exit_code, 0) << a.output;
  EXPECT_EQ(a.output, b.output);
  EXPECT_THAT(a.output, HasSubstr("\"t\":7"));
}

TEST(PythonEnvTest, AProfileThatDoesNotPriceTheEnvironmentIsRefused) {
  const std::string dir = FreshDir("python_unpriced");
  const PonderResult result =
      RunPonder(RunArgs(kCartPole, dir + "/run", "paper2019"), dir);
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output,
              HasSubstr("cost profile paper2019 does not price environment " +
                        kCartPole));
  EXPECT_FALSE(std::filesystem::exists(dir + "/run/episodes.csv"));
}

// `ponder calibrate --env` prices the Python CartPole; the same profile
// with its section copied to the built-in prices both alike, and then the
// two runs are the same run.
TEST(PythonEnvTest, ARunOnThePythonCartPoleIsTheBuiltInsRun) {
  const std::string dir = FreshDir("python_run");
  const std::string measured = dir + "/measured.json";
  const PonderResult calibrated =
      RunPonder({"calibrate", "--env=" + kCartPole, "--batches=1",
                 "--batch_seconds=0.01", "--out=" + measured},
                dir);
  ASSERT_EQ(calibrated.exit_code, 0) << calibrated.output;
  absl::StatusOr<Json> profile = ParseJson(ReadFile(measured).value_or(""));
  ASSERT_TRUE(profile.ok()) << profile.status();
  Json& costs = (*profile)["costs"];
  ASSERT_TRUE(costs.contains(kCartPole)) << DumpJson(*profile);
  EXPECT_FALSE(costs.contains("cartpole"));
  costs["cartpole"] = costs[kCartPole];
  const std::string both = dir + "/both.json";
  ASSERT_TRUE(WriteFileAtomically(both, DumpJson(*profile)).ok());

  const PonderResult python =
      RunPonder(RunArgs(kCartPole, dir + "/python", both), dir);
  const PonderResult builtin =
      RunPonder(RunArgs("cartpole", dir + "/builtin", both), dir);
  ASSERT_EQ(python.exit_code, 0) << python.output;
  ASSERT_EQ(builtin.exit_code, 0) << builtin.output;
  for (const char* file : {"episodes.csv", "learner.csv"}) {
    SCOPED_TRACE(file);
    const std::string episodes = ReadFile(dir + "/python/" + file).value_or("");
    EXPECT_EQ(episodes, ReadFile(dir + "/builtin/" + file).value_or(""));
    EXPECT_FALSE(episodes.empty());
  }
  absl::StatusOr<std::vector<EpisodeRow>> rows = ReadEpisodes(dir + "/python");
  ASSERT_TRUE(rows.ok()) << rows.status();
  EXPECT_GE(rows->size(), 3u);
}

// `ponder check-env` on Python classes: the pure-Python CartPole passes
// every check; each broken class fails the one its fault breaks.
TEST(PythonEnvTest, CheckEnvPassesCartPoleAndNamesEachBrokenClassesFault) {
  const std::string dir = FreshDir("python_check_env");
  const PonderResult good = RunPonder({"check-env", "--env=" + kCartPole}, dir);
  EXPECT_EQ(good.exit_code, 0) << good.output;
  EXPECT_THAT(good.output, AllOf(HasSubstr("PASS save_restore_exact"),
                                 HasSubstr("6 of 6 checks passed")));
  for (const auto& [name, failed] :
       std::vector<std::pair<std::string, std::string>>{
           {"ForgetfulSetState", "FAIL save_restore_exact"},
           {"OutOfBounds", "FAIL observation_bounds"},
           {"NondeterministicReset", "FAIL reset_deterministic"}}) {
    SCOPED_TRACE(name);
    const PonderResult broken =
        RunPonder({"check-env", "--env=" + Broken(name)}, dir);
    EXPECT_EQ(broken.exit_code, 1) << broken.output;
    EXPECT_THAT(broken.output, HasSubstr(failed));
  }
}

TEST(PythonEnvTest, AClassRaisingMidRunFailsTheRunNamingTheException) {
  const std::string dir = FreshDir("python_raises");
  const std::string out = dir + "/run";
  const std::string env = Broken("RaisesInStep");
  // The model raises on its 300th search step: in the run's first
  // episodes, after the first has been recorded.
  std::vector<std::string> args = RunArgs(env, out, "native");
  args[6] = "--cost_profile=" + dir + "/profile.json";
  ASSERT_TRUE(WriteFileAtomically(
                  dir + "/profile.json",
                  absl::StrCat(R"({"name": "flat", "description": "1 us each",
                    "budget_check": "charge", "costs": {"default": {
                    "trace_s": 1e-6, "search_step_s": 1e-6,
                    "replay_path": false, "evaluation_s": 1e-6,
                    "real_step_s": 1e-6, "episode_s": 1e-6, "update_s": 1e-6,
                    "update_sample_s": 0, "training_call_s": 0,
                    "flop_s": 0}, ")",
                               env, R"(": {}}})"))
                  .ok());
  const PonderResult result = RunPonder(args, dir);
  EXPECT_EQ(result.exit_code, 1) << result.output;
  const std::string learner_log = ReadFile(out + "/learner.log").value_or("");
  EXPECT_THAT(result.output + learner_log,
              AllOf(HasSubstr(": step("),
                    HasSubstr("raised RuntimeError: the pole broke at step "
                              "300 ("),
                    HasSubstr("broken_envs.py:")));
  // What was recorded before reads back.
  absl::StatusOr<ExperimentConfig> config = ReadRunConfig(out);
  ASSERT_TRUE(config.ok()) << config.status();
  EXPECT_EQ(config->env.name, env);
  absl::StatusOr<std::vector<EpisodeRow>> rows = ReadEpisodes(out);
  ASSERT_TRUE(rows.ok()) << rows.status();
  EXPECT_GE(rows->size(), 1u);
  EXPECT_TRUE(ReadRunProgress(out).ok());
}

}  // namespace
}  // namespace ponder
