#include "experiment/sweep_report.h"

#include <cmath>
#include <filesystem>

#include "absl/strings/str_split.h"
#include "common/file_util.h"
#include "common/json.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "rundir/run_directory.h"
#include "sweepdir/sweep_directory.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

RunRecord Record(int n_mcts, int seed, std::optional<double> final_value,
                 int episodes, const std::string& planning = "fixed",
                 std::optional<double> traces_per_step = std::nullopt) {
  RunRecord record;
  record.run = {n_mcts, seed, planning};
  record.traces_per_step = traces_per_step;
  record.summary.final_performance = final_value;
  record.summary.episodes = episodes;
  record.summary.real_steps = 10 * episodes;
  record.split[TimeCategory::kPlan] = episodes;
  record.split[TimeCategory::kOther] = episodes;
  return record;
}

TEST(MeanWithErrorTest, MatchesTheDefinition) {
  const std::vector<double> values = {1.0, 2.0, 6.0};
  MeanAndError stats = MeanWithError(values);
  const double mean = 3.0;
  double squares = 0;
  for (double v : values) squares += (v - mean) * (v - mean);
  EXPECT_DOUBLE_EQ(stats.mean, mean);
  ASSERT_TRUE(stats.standard_error.has_value());
  EXPECT_DOUBLE_EQ(*stats.standard_error, std::sqrt(squares / 2 / 3));
  EXPECT_FALSE(MeanWithError({4.0}).standard_error.has_value());
}

TEST(AggregateByBudgetTest, GroupsByNmctsAndMarksTheBest) {
  std::vector<RunRecord> runs = {
      Record(1, 1, 10.0, 100), Record(1, 2, 20.0, 300), Record(8, 1, 50.0, 40),
      Record(8, 2, std::nullopt, 20), Record(64, 1, 30.0, 4)};
  std::vector<BudgetRow> rows = AggregateByBudget(runs);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].n_mcts, 1);
  EXPECT_DOUBLE_EQ(*rows[0].mean_final, 15.0);
  EXPECT_DOUBLE_EQ(rows[0].mean_episodes, 200.0);
  EXPECT_DOUBLE_EQ(rows[0].mean_real_steps, 2000.0);
  EXPECT_DOUBLE_EQ(rows[0].mean_split[TimeCategory::kPlan], 200.0);
  // A run without episodes in the final window is left out of the mean.
  EXPECT_EQ(rows[1].runs, 2);
  EXPECT_EQ(rows[1].runs_with_final, 1);
  EXPECT_DOUBLE_EQ(*rows[1].mean_final, 50.0);
  EXPECT_FALSE(rows[1].standard_error.has_value());
  EXPECT_FALSE(rows[0].best);
  EXPECT_TRUE(rows[1].best);
  EXPECT_FALSE(rows[2].best);
}

TEST(FixedCurveAtTest, LinearInLogNBetweenNeighboursBlankOutside) {
  std::vector<RunRecord> runs = {Record(4, 1, 10.0, 1), Record(16, 1, 30.0, 1),
                                 Record(64, 1, 20.0, 1),
                                 Record(8, 1, 99.0, 1, "kl", 8.0)};
  std::vector<BudgetRow> rows = AggregateByBudget(runs);
  // Halfway between 4 and 16 in log n.
  EXPECT_DOUBLE_EQ(*FixedCurveAt(rows, 8.0), 20.0);
  EXPECT_DOUBLE_EQ(*FixedCurveAt(rows, 16.0), 30.0);
  EXPECT_DOUBLE_EQ(*FixedCurveAt(rows, 32.0), 25.0);
  EXPECT_DOUBLE_EQ(*FixedCurveAt(rows, 4.0), 10.0);
  EXPECT_FALSE(FixedCurveAt(rows, 3.9).has_value());
  EXPECT_FALSE(FixedCurveAt(rows, 65.0).has_value());
  // The kl row is not a point of the fixed curve.
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[3].planning, "kl");
  EXPECT_DOUBLE_EQ(*rows[3].fixed_at_same_traces, 20.0);
  EXPECT_TRUE(rows[3].best);
}

// Run directories as a sweep over fixed, paper and kl leaves them, with
// summary files written here: a fixed run from before traces_per_step, the
// others with it.
class RuleSweepReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "/rule_sweep_report";
    std::filesystem::remove_all(dir_);
    spec_.n_mcts = {4, 16};
    spec_.seeds = 2;
    spec_.planning = {"fixed", "paper", "kl"};
    // (run, final performance, traces_per_step.mean or none)
    WriteRun({4, 1}, 10.0, std::nullopt);
    WriteRun({4, 2}, 12.0, std::nullopt);
    WriteRun({16, 1}, 30.0, 16.0);
    WriteRun({16, 2}, 34.0, 16.0);
    WriteRun({0, 1, "paper"}, 25.0, 19.0);
    WriteRun({0, 2, "paper"}, 27.0, 21.0);
    WriteRun({4, 1, "kl"}, 21.0, 7.0);
    WriteRun({4, 2, "kl"}, 23.0, 9.0);
    WriteRun({16, 1, "kl"}, 40.0, 15.0);  // kl-n16-s2 never finished
  }

  void WriteRun(const SweepRun& run, double final_value,
                std::optional<double> traces_per_step) {
    const RunDirectory files(SweepDirectory(dir_).Run(run.Name()));
    std::filesystem::create_directories(files.dir());
    RunSummary summary;
    summary.env = "cartpole";
    summary.n_mcts = run.n_mcts;
    summary.seed = run.seed;
    summary.final_performance = final_value;
    summary.episodes = 5;
    summary.real_steps = 100;
    summary.finished = true;
    Json json = ToJson(summary);
    if (traces_per_step.has_value()) {
      json["traces_per_step"] = {{"mean", *traces_per_step},
                                 {"by_episode_step", {30.0, 10.0}}};
    }
    ASSERT_TRUE(WriteFileAtomically(files.summary(), DumpJson(json)).ok());
    ASSERT_TRUE(
        WriteFileAtomically(files.budget(), DumpJson(ToJson(BudgetReport())))
            .ok());
  }

  std::string dir_;
  SweepConfig spec_;
};

TEST_F(RuleSweepReportTest, RowsPerRuleAndBudgetWithTheFixedCurveAtTheirMean) {
  EXPECT_THAT(UnfinishedRuns(dir_, spec_),
              ::testing::ElementsAre("9 kl-n16-s2"));
  absl::StatusOr<std::vector<RunRecord>> runs =
      CollectFinishedRuns(dir_, spec_);
  ASSERT_TRUE(runs.ok()) << runs.status();
  ASSERT_EQ(runs->size(), 9u);
  // A fixed run without the entry did n_mcts traces per step.
  EXPECT_DOUBLE_EQ(*(*runs)[0].traces_per_step, 4.0);
  std::vector<BudgetRow> rows = AggregateByBudget(*runs);
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[2].planning, "paper");
  EXPECT_EQ(rows[2].n_mcts, 0);
  EXPECT_EQ(rows[2].runs, 2);
  EXPECT_DOUBLE_EQ(*rows[2].mean_traces_per_step, 20.0);
  EXPECT_FALSE(rows[2].fixed_at_same_traces.has_value());  // beyond 16
  EXPECT_DOUBLE_EQ(*rows[3].mean_traces_per_step, 8.0);
  // Fixed curve: 11 at 4, 32 at 16; at 8, halfway in log n.
  EXPECT_DOUBLE_EQ(*rows[3].fixed_at_same_traces, 21.5);
  EXPECT_EQ(rows[4].runs, 1);
  EXPECT_TRUE(rows[4].best);

  const std::string csv_path = SweepDirectory(dir_).sweep_csv();
  ASSERT_TRUE(WriteSweepCsv(dir_, *runs, rows).ok());
  std::vector<std::string> lines =
      absl::StrSplit(*ReadFile(csv_path), '\n', absl::SkipEmpty());
  ASSERT_EQ(lines.size(), 10u);
  EXPECT_TRUE(lines[0].starts_with("planning,n_mcts,seed,final_performance,"));
  EXPECT_THAT(lines[0], HasSubstr(",traces,traces_per_step,updates,"));
  EXPECT_TRUE(lines[1].starts_with("fixed,4,1,10,")) << lines[1];
  EXPECT_TRUE(lines[5].starts_with("paper,,1,25,")) << lines[5];
  EXPECT_THAT(lines[5], HasSubstr(",runs/paper-s1"));
  EXPECT_TRUE(lines[7].starts_with("kl,4,1,21,")) << lines[7];

  const std::string md_path = SweepDirectory(dir_).results();
  ASSERT_TRUE(WriteResultsMarkdown(dir_, spec_, rows, *runs, {}).ok());
  const std::string results = *ReadFile(md_path);
  EXPECT_THAT(results,
              HasSubstr("| kl | 4 | 2 | 22.00 | 1.00 | 8.0 | 21.50 | +0.50 |"));
  EXPECT_THAT(results, HasSubstr("| paper | own | 2 | 26.00 | 1.00 | 20.0 |  "
                                 "|  |"));
  EXPECT_THAT(results,
              HasSubstr("| fixed | 4 | 2 | 11.00 | 1.00 | 4.0 |  |  |"));
}

}  // namespace
}  // namespace ponder
