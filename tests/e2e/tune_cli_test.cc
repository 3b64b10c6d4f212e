// `ponder tune` end to end, on tiny modeled CartPole runs: it races and
// refines in an ordinary sweep directory, prints its recommendation, and a
// rerun resumes with nothing left to run.
#include <filesystem>
#include <string>
#include <vector>

#include "absl/strings/str_split.h"
#include "common/file_util.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "rundir/run_directory.h"
#include "sweepdir/sweep_config_file.h"
#include "sweepdir/sweep_directory.h"
#include "tests/testing/ponder_process.h"

namespace ponder {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Round 1: n_mcts 1 and 8 with seeds 1-2; round 2 adds the points beside the
// best, cut to the cap of 6 runs.
std::vector<std::string> TuneArgs(const std::string& out) {
  return {"tune",
          "--env=cartpole",
          "--budget=10s",
          "--budget_kind=modeled",
          "--cost_profile=paper2019",
          "--n_mcts=1,8",
          "--first_seeds=2",
          "--max_seeds=4",
          "--max_runs=6",
          "--noplot",
          "--out=" + out};
}

// The printed text from the table's header to the recommendation.
std::string TableAndRecommendation(const std::string& output) {
  const size_t start = output.find("| planning |");
  const size_t end = output.find('\n', output.find("Recommendation:"));
  if (start == std::string::npos || end == std::string::npos) return "";
  return output.substr(start, end - start);
}

// One test: each test of a suite runs in its own process, and the first
// tune is most of the time.
TEST(TuneCliTest, RacesRecommendsAndResumesWithTheSameAnswer) {
  const std::string dir = FreshDir("tune");
  const std::string sweep = dir + "/tune";
  const PonderResult first = RunPonder(TuneArgs(sweep), dir);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_THAT(first.output, HasSubstr("Round 1: the coarse grid, n_mcts 1, "
                                      "8 with seeds 1-2 (4 runs)"));
  EXPECT_THAT(first.output, HasSubstr("Round 2 (best "));
  EXPECT_THAT(first.output, HasSubstr("6 runs in 2 rounds"));
  EXPECT_THAT(first.output, HasSubstr("cap of 6 runs"));
  EXPECT_THAT(TableAndRecommendation(first.output),
              HasSubstr("Recommendation: spend "));
  // sweep.json holds the grid the tune reached; sweep.csv its 6 runs.
  absl::StatusOr<SweepConfig> spec = ReadSweepConfig(sweep);
  ASSERT_TRUE(spec.ok()) << spec.status();
  EXPECT_GT(spec->n_mcts.size(), 2u);
  EXPECT_EQ(spec->seeds, 2);
  absl::StatusOr<std::string> csv = ReadFile(SweepDirectory(sweep).sweep_csv());
  ASSERT_TRUE(csv.ok());
  EXPECT_EQ(
      std::vector<std::string>(absl::StrSplit(*csv, '\n', absl::SkipEmpty()))
          .size(),
      7u);
  absl::StatusOr<std::string> results =
      ReadFile(SweepDirectory(sweep).results());
  ASSERT_TRUE(results.ok());
  EXPECT_THAT(*results, HasSubstr("Chosen by `ponder tune`"));
  EXPECT_THAT(*results, HasSubstr("Round 2 (best "));
  EXPECT_THAT(*results, HasSubstr(TableAndRecommendation(first.output)));

  // A rerun asks for the same runs, finds them finished and agrees.
  const std::string run = SweepDirectory(sweep).Run("n8-s1");
  const auto kept = fs::last_write_time(RunDirectory(run).summary());
  const PonderResult again = RunPonder(TuneArgs(sweep), dir);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("4 runs, 4 already finished, 0 to run"));
  EXPECT_THAT(again.output, HasSubstr("6 runs, 6 already finished, 0 to run"));
  EXPECT_EQ(TableAndRecommendation(again.output),
            TableAndRecommendation(first.output));
  EXPECT_EQ(fs::last_write_time(RunDirectory(run).summary()), kept);
}

TEST(TuneFlagsTest, ARuleWithoutNmctsIsRefused) {
  const std::string dir = FreshDir("tune_paper");
  PonderResult result =
      RunPonder({"tune", "--planning=paper", "--out=" + dir + "/tune"}, dir);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, HasSubstr("sets its own traces"));
  EXPECT_FALSE(fs::exists(dir + "/tune"));
}

}  // namespace
}  // namespace ponder
