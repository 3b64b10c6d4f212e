// A modeled budget makes a sync run a function of its settings: the same
// run twice, and once more while other processes load every core, writes
// byte-identical episodes.csv and learner.csv. Real processes, real sockets.
#include <unistd.h>

#include <algorithm>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/file_util.h"
#include "common/json.h"
#include "experiment/child_process.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testing/ponder_process.h"

namespace ponder {
namespace {

struct RunFiles {
  std::string episodes;
  std::string learner;
  double elapsed_s = 0.0;
};

RunFiles RunModeled(const std::string& dir, const std::string& name,
                    const std::vector<std::string>& flags) {
  const std::string out = absl::StrCat(dir, "/", name);
  std::vector<std::string> args = {
      "run",      "--env=cartpole",        "--n_mcts=4",
      "--seed=5", "--budget_kind=modeled", "--out=" + out};
  args.insert(args.end(), flags.begin(), flags.end());
  PonderResult result = RunPonder(args, dir);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  RunFiles files;
  files.episodes = ReadFile(out + "/episodes.csv").value_or("");
  files.learner = ReadFile(out + "/learner.csv").value_or("");
  absl::StatusOr<Json> budget =
      ParseJson(ReadFile(out + "/budget.json").value_or(""));
  EXPECT_TRUE(budget.ok()) << budget.status();
  if (budget.ok()) {
    files.elapsed_s = JsonGet<double>(*budget, "elapsed_s").value_or(0);
  }
  return files;
}

// Busy loops on every core for as long as the object lives.
class Load {
 public:
  explicit Load(const std::string& dir) {
    for (long i = 0; i < 2 * sysconf(_SC_NPROCESSORS_ONLN); ++i) {
      absl::StatusOr<ChildProcess> spinner = ChildProcess::Spawn(
          {.argv = {"/bin/sh", "-c", "while :; do :; done"},
           .log_path = absl::StrCat(dir, "/load-", i, ".log"),
           .name = "load"});
      EXPECT_TRUE(spinner.ok()) << spinner.status();
      if (spinner.ok()) spinners_.push_back(std::move(*spinner));
    }
  }
  ~Load() {
    for (ChildProcess& spinner : spinners_) spinner.Stop(/*grace_s=*/1.0);
  }

 private:
  std::vector<ChildProcess> spinners_;
};

class ModeledRunTest : public ::testing::TestWithParam<const char*> {};

TEST_P(ModeledRunTest, SameSettingsGiveTheSameFilesUnderAnyLoad) {
  const std::string profile = GetParam();
  const std::string dir = FreshDir("modeled_" + profile);
  // paper2019 checks the budget between episodes, native at every charge:
  // both stopping rules must land on the same point every time.
  const std::vector<std::string> flags = {
      "--cost_profile=" + profile,
      profile == "paper2019" ? "--budget=120s" : "--budget=1.5s"};
  const RunFiles first = RunModeled(dir, "first", flags);
  const RunFiles second = RunModeled(dir, "second", flags);
  RunFiles loaded;
  {
    Load load(dir);
    loaded = RunModeled(dir, "loaded", flags);
  }
  // Enough episodes and publications that a difference would show.
  EXPECT_GT(std::count(first.episodes.begin(), first.episodes.end(), '\n'), 10);
  EXPECT_GT(std::count(first.learner.begin(), first.learner.end(), '\n'), 10);
  EXPECT_EQ(first.episodes, second.episodes);
  EXPECT_EQ(first.learner, second.learner);
  EXPECT_EQ(first.episodes, loaded.episodes);
  EXPECT_EQ(first.learner, loaded.learner);
  EXPECT_EQ(first.elapsed_s, second.elapsed_s);
  EXPECT_EQ(first.elapsed_s, loaded.elapsed_s);
}

INSTANTIATE_TEST_SUITE_P(Profiles, ModeledRunTest,
                         ::testing::Values("paper2019", "native"));

TEST(ModeledRunTest, ABadProfileIsRefusedBeforeAnythingStarts) {
  const std::string dir = FreshDir("modeled_bad_profile");
  const std::string broken = dir + "/broken.json";
  ASSERT_TRUE(WriteFileAtomically(broken, "{\"name\": \"x\"}").ok());
  for (const auto& [profile, expected] :
       std::vector<std::pair<std::string, std::string>>{
           {"nonesuch", "neither a built-in profile"},
           {broken, "description"}}) {
    PonderResult result =
        RunPonder({"run", "--budget_kind=modeled", "--cost_profile=" + profile,
                   "--out=" + dir + "/run"},
                  dir);
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_THAT(result.output, ::testing::HasSubstr(expected));
  }
}

}  // namespace
}  // namespace ponder
