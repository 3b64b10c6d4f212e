// `ponder sweep` and `ponder plot` end to end, on tiny CartPole runs.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "common/file_util.h"
#include "experiment/child_process.h"
#include "experiment/sweep_report.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "rundir/run_directory.h"
#include "rundir/run_reader.h"
#include "sweepdir/sweep_directory.h"
#include "sweepdir/sweep_lock.h"
#include "tests/testing/ponder_process.h"

namespace ponder {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Two budgets x two seeds; a CPU budget lets two runs share the machine
// fairly, so the sweep takes half the time.
std::vector<std::string> SweepArgs(const std::string& out,
                                   const std::string& budget) {
  return {"sweep",        "--env=cartpole",        "--n_mcts=1,8",
          "--seeds=2",    "--budget=" + budget,    "--budget_kind=cpu",
          "--parallel=2", "--checkpoint_every=1s", "--noplot",
          "--out=" + out};
}

fs::file_time_type SummaryTime(const std::string& sweep, const char* run) {
  return fs::last_write_time(
      RunDirectory(SweepDirectory(sweep).Run(run)).summary());
}

class SweepCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(FreshDir("sweep"));
    sweep_ = new std::string(*dir_ + "/sweep");
    first_ = new PonderResult(RunPonder(SweepArgs(*sweep_, "2s"), *dir_));
  }
  static void TearDownTestSuite() {
    delete first_;
    delete sweep_;
    delete dir_;
  }
  static std::string* dir_;
  static std::string* sweep_;
  static PonderResult* first_;
};
std::string* SweepCliTest::dir_ = nullptr;
std::string* SweepCliTest::sweep_ = nullptr;
PonderResult* SweepCliTest::first_ = nullptr;

TEST_F(SweepCliTest, TablesEqualWhatTheRunsSummariesSay) {
  ASSERT_EQ(first_->exit_code, 0) << first_->output;
  EXPECT_THAT(first_->output, HasSubstr("2 at a time"));
  absl::StatusOr<std::string> csv =
      ReadFile(SweepDirectory(*sweep_).sweep_csv());
  ASSERT_TRUE(csv.ok());
  std::vector<std::string> lines =
      absl::StrSplit(*csv, '\n', absl::SkipEmpty());
  ASSERT_EQ(lines.size(), 5u);  // header + 4 runs
  const std::vector<std::string> header = absl::StrSplit(lines[0], ',');
  auto column = [&](const std::string& name) {
    return std::find(header.begin(), header.end(), name) - header.begin();
  };
  std::map<int, std::vector<double>> finals;
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> cells = absl::StrSplit(lines[i], ',');
    absl::StatusOr<RunSummary> summary =
        ReadRunSummary(*sweep_ + "/" + cells[column("dir")]);
    ASSERT_TRUE(summary.ok()) << summary.status();
    EXPECT_EQ(cells[column("planning")], "fixed");
    EXPECT_EQ(cells[column("n_mcts")], std::to_string(summary->n_mcts));
    EXPECT_EQ(cells[column("seed")], std::to_string(summary->seed));
    EXPECT_EQ(cells[column("episodes")], std::to_string(summary->episodes));
    EXPECT_EQ(cells[column("real_steps")], std::to_string(summary->real_steps));
    if (summary->final_performance.has_value()) {
      double value = 0;
      ASSERT_TRUE(absl::SimpleAtod(cells[column("final_performance")], &value));
      EXPECT_EQ(value, *summary->final_performance);
      finals[summary->n_mcts].push_back(value);
    }
  }
  // results.md: each budget's row shows the mean and standard error of its
  // runs' final performance.
  absl::StatusOr<std::string> results =
      ReadFile(SweepDirectory(*sweep_).results());
  ASSERT_TRUE(results.ok());
  for (const auto& [n_mcts, values] : finals) {
    const std::string prefix = "| fixed | " + std::to_string(n_mcts) + " | ";
    const size_t at = results->find(prefix);
    ASSERT_NE(at, std::string::npos) << n_mcts;
    const std::string row = results->substr(at, results->find('\n', at) - at);
    std::vector<std::string> cells = absl::StrSplit(row, '|');
    // cells: "", planning, n_mcts, runs, mean, s.e., traces / step, ...
    std::string mean_text(absl::StripAsciiWhitespace(cells[4]));
    mean_text = mean_text.substr(mean_text.find_first_not_of('*'));
    double mean = 0, error = 0;
    ASSERT_TRUE(
        absl::SimpleAtod(mean_text.substr(0, mean_text.find('*')), &mean))
        << row;
    MeanAndError expected = MeanWithError(values);
    // results.md rounds to two decimals: half a hundredth, plus the binary
    // error of a value like 33.375 that rounds up.
    constexpr double kRounding = 0.005 + 1e-9;
    EXPECT_NEAR(mean, expected.mean, kRounding) << row;
    if (expected.standard_error.has_value()) {
      ASSERT_TRUE(
          absl::SimpleAtod(absl::StripAsciiWhitespace(cells[5]), &error))
          << row;
      EXPECT_NEAR(error, *expected.standard_error, kRounding) << row;
    }
  }
  EXPECT_THAT(*results, HasSubstr("(best)"));
  EXPECT_THAT(*results, HasSubstr("Where the time went"));
}

// The lines of the first Markdown table in `text` whose header begins
// `header`, from the header to the last row.
std::vector<std::string> TableLines(const std::string& text,
                                    const std::string& header) {
  std::vector<std::string> table;
  for (absl::string_view line : absl::StrSplit(text, '\n')) {
    if (absl::StartsWith(line, table.empty() ? header : "|")) {
      table.emplace_back(line);
    } else if (!table.empty()) {
      break;
    }
  }
  return table;
}

// `ponder sweep` prints results.md's table of final performance when it
// finishes, row for row, so nobody needs to parse results.md to see it.
TEST_F(SweepCliTest, PrintsTheResultsTable) {
  ASSERT_EQ(first_->exit_code, 0) << first_->output;
  absl::StatusOr<std::string> results =
      ReadFile(SweepDirectory(*sweep_).results());
  ASSERT_TRUE(results.ok()) << results.status();
  const std::string header = "| planning | n_mcts | runs |";
  const std::vector<std::string> written = TableLines(*results, header);
  ASSERT_EQ(written.size(), 4u);  // header, separator, n_mcts 1 and 8
  EXPECT_TRUE(written[2].starts_with("| fixed | 1 | 2 |")) << written[2];
  EXPECT_TRUE(written[3].starts_with("| fixed | 8 | 2 |")) << written[3];
  EXPECT_EQ(TableLines(first_->output, header), written) << first_->output;
  // The recommendation follows the table, in both.
  const size_t at = first_->output.find("Recommendation: ");
  ASSERT_NE(at, std::string::npos) << first_->output;
  const std::string line =
      first_->output.substr(at, first_->output.find('\n', at) - at);
  EXPECT_THAT(*results, HasSubstr(written.back() + "\n\n" + line + "\n"));
}

TEST_F(SweepCliTest, RerunSkipsFinishedRunsAndRedoesADeletedOne) {
  ASSERT_EQ(first_->exit_code, 0) << first_->output;
  const auto kept = SummaryTime(*sweep_, "n8-s1");
  PonderResult again = RunPonder(SweepArgs(*sweep_, "2s"), *dir_);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("4 already finished, 0 to run"));
  EXPECT_EQ(SummaryTime(*sweep_, "n8-s1"), kept);

  fs::remove_all(SweepDirectory(*sweep_).Run("n1-s2"));
  PonderResult redo = RunPonder(SweepArgs(*sweep_, "2s"), *dir_);
  ASSERT_EQ(redo.exit_code, 0) << redo.output;
  EXPECT_THAT(redo.output, HasSubstr("3 already finished, 1 to run"));
  EXPECT_TRUE(RunFinished(SweepDirectory(*sweep_).Run("n1-s2")));
  EXPECT_EQ(SummaryTime(*sweep_, "n8-s1"), kept);
}

TEST_F(SweepCliTest, ChangedSettingIsRefusedNamingIt) {
  ASSERT_EQ(first_->exit_code, 0) << first_->output;
  const auto kept = SummaryTime(*sweep_, "n1-s1");
  PonderResult mixed = RunPonder(SweepArgs(*sweep_, "3s"), *dir_);
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_THAT(mixed.output, HasSubstr("--budget=2s"));
  EXPECT_THAT(mixed.output, HasSubstr("--budget=3s"));
  EXPECT_EQ(SummaryTime(*sweep_, "n1-s1"), kept);
}

TEST(SweepFlagsTest, UnfairParallelWallBudgetIsRefused) {
  const std::string dir = FreshDir("sweep_unfair");
  PonderResult result = RunPonder({"sweep", "--n_mcts=1,2", "--parallel=64",
                                   "--budget=1s", "--out=" + dir + "/sweep"},
                                  dir);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, HasSubstr("--parallel"));
  EXPECT_FALSE(fs::exists(dir + "/sweep"));
}

bool HaveMatplotlib() {
  return std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") ==
         0;
}

TEST_F(SweepCliTest, PlotMakesEveryFigure) {
  ASSERT_EQ(first_->exit_code, 0) << first_->output;
  if (!HaveMatplotlib()) {
    GTEST_SKIP() << "matplotlib is missing for /usr/bin/python3 "
                    "(apt-get install python3-matplotlib)";
  }
  PonderResult plot = RunPonder({"plot", *sweep_}, *dir_);
  ASSERT_EQ(plot.exit_code, 0) << plot.output;
  for (const char* figure : {"learning_curves", "tradeoff", "time_split"}) {
    for (const char* extension : {".png", ".svg"}) {
      const std::string path =
          SweepDirectory(*sweep_).figures() + "/" + figure + extension;
      EXPECT_TRUE(fs::exists(path) && fs::file_size(path) > 0) << path;
    }
  }
}

TEST(RaceCarPlotTest, PolicyEntropyMapsFromCheckpoints) {
  if (!HaveMatplotlib()) {
    GTEST_SKIP() << "matplotlib is missing for /usr/bin/python3 "
                    "(apt-get install python3-matplotlib)";
  }
  const std::string dir = FreshDir("sweep_racecar");
  const std::string sweep = dir + "/sweep";
  PonderResult result =
      RunPonder({"sweep", "--env=racecar", "--n_mcts=2", "--seeds=1",
                 "--budget=3s", "--checkpoint_every=1s", "--out=" + sweep},
                dir);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  for (const char* extension : {".png", ".svg"}) {
    EXPECT_TRUE(fs::exists(SweepDirectory(sweep).figures() + "/policy_entropy" +
                           std::string(extension)));
  }
  // Beside every checkpoint the learner keeps the states visited (the replay
  // buffer's ball positions), and each map's index row points at a copy.
  int checkpoints = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(
           RunDirectory(SweepDirectory(sweep).Run("n2-s1")).checkpoints())) {
    const std::string path = entry.path().string();
    if (!path.ends_with(".bin")) continue;
    ++checkpoints;
    absl::StatusOr<std::string> states =
        ReadFile(path.substr(0, path.size() - 4) + ".states.csv");
    ASSERT_TRUE(states.ok()) << states.status();
    EXPECT_TRUE(states->starts_with("o0,o1\n")) << path;
    EXPECT_GT(std::count(states->begin(), states->end(), '\n'), 1) << path;
  }
  EXPECT_GT(checkpoints, 0);
  absl::StatusOr<std::string> index =
      ReadFile(SweepDirectory(sweep).entropy_index());
  ASSERT_TRUE(index.ok()) << index.status();
  std::vector<std::string> rows =
      absl::StrSplit(*index, '\n', absl::SkipEmpty());
  ASSERT_GT(rows.size(), 1u);
  EXPECT_THAT(rows[0], HasSubstr(",states"));
  for (size_t i = 1; i < rows.size(); ++i) {
    const std::string states_file = rows[i].substr(rows[i].rfind(',') + 1);
    ASSERT_FALSE(states_file.empty()) << rows[i];
    EXPECT_TRUE(fs::exists(SweepDirectory(sweep).FigureData(states_file)));
  }
}

}  // namespace
}  // namespace ponder

namespace ponder {
namespace {

// A preset runs on the modeled clock unless the command line says otherwise,
// even when it names the flag's default value.
TEST(SweepPresetTest, ThePresetsModeledBudgetGivesWayToAGivenKind) {
  const std::string dir = FreshDir("sweep_preset");
  for (const auto& [flag, kind] :
       std::vector<std::pair<std::string, std::string>>{
           {"", "modeled"}, {"--budget_kind=wall", "wall"}}) {
    const std::string out = dir + "/" + kind;
    std::vector<std::string> args = {"sweep",
                                     "--preset=paper-cartpole",
                                     "--budget_scale=0.002",
                                     "--n_mcts=2",
                                     "--seeds=1",
                                     "--noplot",
                                     "--out=" + out};
    if (!flag.empty()) args.push_back(flag);
    PonderResult result = RunPonder(args, dir);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    absl::StatusOr<RunSummary> summary =
        ReadRunSummary(SweepDirectory(out).Run("n2-s1"));
    ASSERT_TRUE(summary.ok()) << summary.status();
    EXPECT_EQ(BudgetKindName(summary->budget_kind), kind);
    EXPECT_DOUBLE_EQ(summary->budget_s, 1.0);  // 500 s x 0.002
  }
}

}  // namespace
}  // namespace ponder

namespace ponder {
namespace {

// A small sweep on the modeled clock, whose runs do not depend on the
// machine or on which process made them.
std::vector<std::string> ModeledSweepArgs(const std::string& out) {
  return {"sweep",           "--env=cartpole",
          "--n_mcts=1,4",    "--seeds=2",
          "--budget=2s",     "--budget_kind=modeled",
          "--schedule=sync", "--cost_profile=paper2019",
          "--noplot",        "--out=" + out};
}

// `ponder sweep ARGS` with JOB_COMPLETION_INDEX=index, as a pod of the
// Indexed Job runs it.
PonderResult RunIndex(const std::vector<std::string>& args, int index,
                      const std::string& log_dir) {
  setenv("JOB_COMPLETION_INDEX", std::to_string(index).c_str(), 1);
  PonderResult result = RunPonder(args, log_dir);
  unsetenv("JOB_COMPLETION_INDEX");
  return result;
}

TEST(SweepFanOutTest, EveryIndexAsItsOwnProcessAggregatesToTheSameSweep) {
  const std::string dir = FreshDir("sweep_fan_out");
  const std::string whole = dir + "/whole";
  const std::string fanned = dir + "/fanned";
  PonderResult one = RunPonder(ModeledSweepArgs(whole), dir);
  ASSERT_EQ(one.exit_code, 0) << one.output;

  std::vector<std::string> index_args = ModeledSweepArgs(fanned);
  index_args.push_back("--only_index=env");
  // Two indexes at a time in one directory, as pods share a volume.
  const std::vector<std::string> names = {"n1-s1", "n1-s2", "n4-s1", "n4-s2"};
  for (int index = 0; index < 4; index += 2) {
    std::vector<ChildProcess> pair;
    for (int i = index; i < index + 2; ++i) {
      std::vector<std::string> argv = {
          "/usr/bin/env", "JOB_COMPLETION_INDEX=" + std::to_string(i),
          PONDER_BINARY};
      argv.insert(argv.end(), index_args.begin(), index_args.end());
      absl::StatusOr<ChildProcess> child = ChildProcess::Spawn(
          {.argv = argv,
           .log_path = dir + "/index-" + std::to_string(i) + ".log",
           .name = "index"});
      ASSERT_TRUE(child.ok()) << child.status();
      pair.push_back(*std::move(child));
    }
    for (int i = 0; i < 2; ++i) {
      const std::string log = pair[i].log_path();
      EXPECT_EQ(*pair[i].WaitFor(600.0), 0) << ReadFile(log).value_or("");
      EXPECT_THAT(ReadFile(log).value_or(""), HasSubstr(names[index + i]));
    }
  }
  // Each index did its run alone and wrote no tables.
  for (const std::string& name : names) {
    EXPECT_TRUE(RunFinished(SweepDirectory(fanned).Run(name))) << name;
  }
  EXPECT_FALSE(fs::exists(SweepDirectory(fanned).sweep_csv()));

  PonderResult aggregate =
      RunPonder({"sweep", "--aggregate=" + fanned, "--noplot"}, dir);
  ASSERT_EQ(aggregate.exit_code, 0) << aggregate.output;
  absl::StatusOr<std::string> whole_csv =
      ReadFile(SweepDirectory(whole).sweep_csv());
  absl::StatusOr<std::string> fanned_csv =
      ReadFile(SweepDirectory(fanned).sweep_csv());
  ASSERT_TRUE(whole_csv.ok() && fanned_csv.ok());
  EXPECT_EQ(*fanned_csv, *whole_csv);
  EXPECT_THAT(ReadFile(SweepDirectory(fanned).results()).value_or(""),
              HasSubstr("Aggregated by `ponder sweep --aggregate`"));
  // --aggregate prints the table too.
  EXPECT_THAT(aggregate.output, HasSubstr("\n| fixed | 4 | 2 | "));

  // A finished index is not redone; an index beyond the grid is refused.
  const auto kept = SummaryTime(fanned, "n4-s1");
  PonderResult again = RunIndex(index_args, 2, dir);
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("1 already finished, 0 to run"));
  EXPECT_EQ(SummaryTime(fanned, "n4-s1"), kept);
  PonderResult beyond = RunIndex(index_args, 4, dir);
  EXPECT_EQ(beyond.exit_code, 2);
  EXPECT_THAT(beyond.output, HasSubstr("0..3"));

  // Another grid in the same directory would give indexes other meanings.
  std::vector<std::string> other = index_args;
  other[2] = "--n_mcts=1,4,8";
  PonderResult regrid = RunIndex(other, 0, dir);
  EXPECT_EQ(regrid.exit_code, 2);
  EXPECT_THAT(regrid.output, HasSubstr("--n_mcts=1,4 --seeds=2"));

  // A missing run: named, non-zero, nothing written; --allow_missing
  // aggregates the rest.
  fs::remove_all(SweepDirectory(fanned).Run("n1-s2"));
  fs::remove(SweepDirectory(fanned).sweep_csv());
  PonderResult missing =
      RunPonder({"sweep", "--aggregate=" + fanned, "--noplot"}, dir);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_THAT(missing.output, HasSubstr("1 n1-s2"));
  EXPECT_FALSE(fs::exists(SweepDirectory(fanned).sweep_csv()));
  PonderResult allowed = RunPonder(
      {"sweep", "--aggregate=" + fanned, "--allow_missing", "--noplot"}, dir);
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_THAT(allowed.output, HasSubstr("1 n1-s2"));
  std::vector<std::string> rows =
      absl::StrSplit(ReadFile(SweepDirectory(fanned).sweep_csv()).value_or(""),
                     '\n', absl::SkipEmpty());
  EXPECT_EQ(rows.size(), 4u);  // header + 3 runs
}

// A whole sweep and single indexes exclude each other in one directory.
TEST(SweepFanOutTest, AnIndexRefusesADirectoryAWholeSweepHolds) {
  const std::string dir = FreshDir("sweep_index_lock");
  const std::string sweep = dir + "/sweep";
  fs::create_directories(sweep);
  absl::StatusOr<SweepLock> whole = SweepLock::Acquire(sweep);
  ASSERT_TRUE(whole.ok()) << whole.status();
  std::vector<std::string> args = ModeledSweepArgs(sweep);
  args.push_back("--only_index=0");
  PonderResult refused = RunPonder(args, dir);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.output, HasSubstr("a whole `ponder sweep` works in"));
  EXPECT_FALSE(fs::exists(SweepDirectory(sweep).runs()));
}

}  // namespace
}  // namespace ponder
