// sweep.csv and results.md: their layout, and results.md's table of final
// performance as ResultsTable() gives it to `ponder sweep` to print.
#include "sweepdir/sweep_tables.h"

#include <filesystem>
#include <string>
#include <vector>

#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/file_util.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "sweepdir/recommendation.h"
#include "sweepdir/sweep_directory.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

class SweepTablesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "/sweep_tables";
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    for (int seed : {1, 2}) {
      RunRecord record;
      record.run = {8, seed};
      record.dir = SweepDirectory::RunFolder(record.run.Name());
      record.summary.final_performance = 10.0 * seed;
      record.summary.episodes = 4;
      record.traces_per_step = 8.0;
      runs_.push_back(record);
    }
    BudgetRow fixed;
    fixed.n_mcts = 8;
    fixed.runs = 2;
    fixed.runs_with_final = 2;
    fixed.mean_final = 15.0;
    fixed.standard_error = 5.0;
    fixed.best = true;
    BudgetRow paper;
    paper.planning = "paper";
    paper.runs = 1;
    rows_ = {fixed, paper};
  }

  std::string dir_;
  std::vector<RunRecord> runs_;
  std::vector<BudgetRow> rows_;
};

TEST_F(SweepTablesTest, TheCsvHasOneRowPerRunUnderItsColumns) {
  ASSERT_TRUE(WriteSweepCsv(dir_, runs_, rows_).ok());
  absl::StatusOr<std::string> csv = ReadFile(SweepDirectory(dir_).sweep_csv());
  ASSERT_TRUE(csv.ok()) << csv.status();
  const std::vector<std::string> lines =
      absl::StrSplit(*csv, '\n', absl::SkipEmpty());
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], absl::StrJoin(SweepCsvColumns(), ","));
  EXPECT_TRUE(lines[2].starts_with("fixed,8,2,20,")) << lines[2];
  // The statistics follow dir: seed 2's difference to the best's seed 2
  // (itself), then its row's (none computed here: the rows are given).
  EXPECT_TRUE(lines[2].ends_with(",runs/n8-s2,0,,,,,,0,1")) << lines[2];
}

TEST_F(SweepTablesTest, ResultsHoldTheTableThatIsPrinted) {
  ASSERT_TRUE(WriteResultsMarkdown(dir_, SweepConfig{.n_mcts = {8}, .seeds = 2},
                                   rows_, runs_, {"A note."})
                  .ok());
  absl::StatusOr<std::string> results =
      ReadFile(SweepDirectory(dir_).results());
  ASSERT_TRUE(results.ok()) << results.status();
  const std::string table = ResultsTable(rows_);
  const std::vector<std::string> lines =
      absl::StrSplit(table, '\n', absl::SkipEmpty());
  ASSERT_EQ(lines.size(), 4u);  // header, separator, two rows
  EXPECT_TRUE(lines[0].starts_with("| planning | n_mcts | runs |"));
  EXPECT_TRUE(
      lines[2].starts_with("| fixed | 8 | 2 | **15.00** (best) | 5.00 |"))
      << lines[2];
  EXPECT_TRUE(lines[3].starts_with(
      "| paper | own | 1 (0 with episodes in the final window) | n/a |"))
      << lines[3];
  // The table, whole, between the explanation and the time split.
  EXPECT_THAT(*results,
              HasSubstr("\n\n" + table + "\n" + Recommendation(rows_) +
                        "\n\n## Where the time went"));
  EXPECT_THAT(*results, HasSubstr("A note."));
}

}  // namespace
}  // namespace ponder
