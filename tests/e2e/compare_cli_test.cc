// `ponder compare` end to end, on tiny modeled CartPole sweeps.
#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/file_util.h"
#include "common/json.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "rundir/run_directory.h"
#include "sweepdir/sweep_directory.h"
#include "tests/testing/ponder_process.h"

namespace ponder {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

// A sweep whose runs depend only on its settings (a modeled budget), with
// `extra` flags.
std::vector<std::string> SweepArgs(const std::string& out,
                                   std::vector<std::string> extra) {
  std::vector<std::string> args = {"sweep",
                                   "--env=cartpole",
                                   "--seeds=2",
                                   "--budget=1s",
                                   "--budget_kind=modeled",
                                   "--schedule=sync",
                                   "--cost_profile=paper2019",
                                   "--noplot",
                                   "--out=" + out};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

std::vector<std::string> Lines(const std::string& path) {
  return absl::StrSplit(ReadFile(path).value_or(""), '\n', absl::SkipEmpty());
}

// A sweep.csv line without its `dir` cell, which names where the run is.
std::string WithoutDir(const std::string& line, size_t dir_column) {
  std::vector<std::string> cells = absl::StrSplit(line, ',');
  cells.erase(cells.begin() + dir_column);
  return absl::StrJoin(cells, ",");
}

size_t DirColumn(const std::string& header) {
  const std::vector<std::string> names = absl::StrSplit(header, ',');
  return std::find(names.begin(), names.end(), "dir") - names.begin();
}

// Each sweep (its --out and extra flags), each expected to succeed.
void RunSweeps(
    const std::string& log_dir,
    const std::vector<std::pair<std::string, std::vector<std::string>>>&
        sweeps) {
  for (const auto& [out, extra] : sweeps) {
    PonderResult sweep = RunPonder(SweepArgs(out, extra), log_dir);
    ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
  }
}

TEST(CompareCliTest, SplitSweepsGiveTheWholeSweepsTableAndASettingAnAxis) {
  const std::string dir = FreshDir("compare");
  const std::string whole = dir + "/whole";
  const std::string fixed = dir + "/fixed";
  const std::string gumbel = dir + "/gumbel";
  const std::string sharp = dir + "/gumbel-c0.01";
  const std::string floored = dir + "/gumbel-floor0.5";
  ASSERT_NO_FATAL_FAILURE(RunSweeps(
      dir,
      {{whole, {"--planning=fixed,gumbel", "--n_mcts=2,4"}},
       {fixed, {"--planning=fixed", "--n_mcts=2,4"}},
       {gumbel, {"--planning=gumbel", "--n_mcts=2,4"}},
       {sharp, {"--planning=gumbel", "--n_mcts=2,4", "--gumbel_c_scale=0.01"}},
       {floored,
        {"--planning=gumbel", "--n_mcts=2,4", "--gumbel_spread_floor=0.5"}}}));

  // One rule per directory, the same settings: the one sweep's statistics,
  // every run's cell, the recommendation.
  const std::string split = dir + "/split";
  PonderResult compared =
      RunPonder({"compare", "--out=" + split, fixed, gumbel}, dir);
  ASSERT_EQ(compared.exit_code, 0) << compared.output;
  const std::vector<std::string> whole_csv =
      Lines(SweepDirectory(whole).sweep_csv());
  const std::vector<std::string> split_csv =
      Lines(SweepDirectory(split).sweep_csv());
  ASSERT_EQ(whole_csv.size(), 9u);
  ASSERT_EQ(split_csv.size(), whole_csv.size());
  const size_t dir_column = DirColumn(whole_csv[0]);
  for (size_t i = 0; i < whole_csv.size(); ++i) {
    EXPECT_EQ(WithoutDir(split_csv[i], dir_column),
              WithoutDir(whole_csv[i], dir_column));
  }
  // `dir` leads from the comparison to the run.
  EXPECT_THAT(split_csv[1], HasSubstr(",../fixed/runs/n2-s1,"));
  EXPECT_THAT(split_csv[8], HasSubstr(",../gumbel/runs/gumbel-n4-s2,"));
  const std::string whole_results =
      ReadFile(SweepDirectory(whole).results()).value_or("");
  const std::string split_results =
      ReadFile(SweepDirectory(split).results()).value_or("");
  const std::string recommendation =
      whole_results.substr(whole_results.find("Recommendation:"));
  EXPECT_THAT(split_results,
              HasSubstr(recommendation.substr(0, recommendation.find('\n'))));
  EXPECT_THAT(split_results,
              HasSubstr("from the finished runs of 2 sweep directories: `" +
                        fixed + "` (4 finished runs), `" + gumbel + "`"));
  EXPECT_THAT(compared.output, HasSubstr("\n| gumbel | 4 | 2 | "));
  EXPECT_THAT(compared.output, HasSubstr("Recommendation:"));

  // A rule's setting changed: an axis, each value a combination of its own.
  const std::string axis = dir + "/axis";
  PonderResult with_axis =
      RunPonder({"compare", "--out=" + axis, fixed, gumbel, sharp}, dir);
  ASSERT_EQ(with_axis.exit_code, 0) << with_axis.output;
  const std::vector<std::string> axis_csv =
      Lines(SweepDirectory(axis).sweep_csv());
  // Fixed runs do not read gumbel_c_scale: they are listed, and judged,
  // under both of its values.
  ASSERT_EQ(axis_csv.size(), 17u);
  EXPECT_THAT(axis_csv[0], StartsWith("gumbel_c_scale,planning,n_mcts,seed,"));
  EXPECT_THAT(axis_csv[1], StartsWith("1,fixed,2,1,"));
  EXPECT_THAT(axis_csv[8], StartsWith("1,gumbel,4,2,"));
  EXPECT_THAT(axis_csv[9], StartsWith("0.01,fixed,2,1,"));
  EXPECT_THAT(axis_csv[13], StartsWith("0.01,gumbel,2,1,"));
  for (size_t i = 1; i <= 4; ++i) {
    const std::vector<std::string> one = absl::StrSplit(axis_csv[i], ',');
    const std::vector<std::string> sharp_group =
        absl::StrSplit(axis_csv[i + 8], ',');
    for (size_t column :
         {size_t{1}, size_t{2}, size_t{3}, size_t{4}, dir_column + 1}) {
      EXPECT_EQ(sharp_group[column], one[column]) << axis_csv[i + 8];
    }
  }
  // The first combination is the whole sweep.
  for (size_t i = 1; i <= 8; ++i) {
    EXPECT_EQ(WithoutDir(axis_csv[i], dir_column + 1),
              "1," + WithoutDir(whole_csv[i], dir_column));
  }
  const std::string axis_results =
      ReadFile(SweepDirectory(axis).results()).value_or("");
  EXPECT_THAT(axis_results, HasSubstr("across `--gumbel_c_scale=1,0.01`"));
  EXPECT_THAT(axis_results,
              HasSubstr("`--gumbel_c_scale=0.01`: Recommendation"));
  const std::string shared =
      axis_results.substr(axis_results.find("Settings shared by every run:"));
  EXPECT_THAT(shared.substr(0, shared.find("; seeds")),
              Not(HasSubstr("gumbel_c_scale")));

  // Two rule options changed in two sweeps: fixed is listed under the two
  // combinations gumbel ran, not under (1, 0), which no gumbel run has.
  const std::string two_axes = dir + "/two-axes";
  PonderResult with_two =
      RunPonder({"compare", "--out=" + two_axes, fixed, sharp, floored}, dir);
  ASSERT_EQ(with_two.exit_code, 0) << with_two.output;
  const std::vector<std::string> two_csv =
      Lines(SweepDirectory(two_axes).sweep_csv());
  ASSERT_EQ(two_csv.size(), 17u);
  EXPECT_THAT(two_csv[0],
              StartsWith("gumbel_c_scale,gumbel_spread_floor,planning,"));
  size_t fixed_rows = 0;
  for (const std::string& line : two_csv) {
    EXPECT_THAT(line, Not(StartsWith("1,0,")));
    if (absl::StrContains(line, ",fixed,")) ++fixed_rows;
  }
  EXPECT_EQ(fixed_rows, 8u);

  // The same inputs, the same bytes; an earlier comparison is overwritten.
  const std::string csv_before =
      ReadFile(SweepDirectory(axis).sweep_csv()).value_or("");
  PonderResult again =
      RunPonder({"compare", "--out=" + axis, fixed, gumbel, sharp}, dir);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(ReadFile(SweepDirectory(axis).sweep_csv()).value_or(""),
            csv_before);
  EXPECT_EQ(ReadFile(SweepDirectory(axis).results()).value_or(""),
            axis_results);

  // A run in two directories with the same results counts once...
  const std::string twice = dir + "/twice";
  PonderResult overlapping =
      RunPonder({"compare", "--out=" + twice, fixed, whole}, dir);
  ASSERT_EQ(overlapping.exit_code, 0) << overlapping.output;
  EXPECT_EQ(Lines(SweepDirectory(twice).sweep_csv()).size(), 9u);
  EXPECT_THAT(ReadFile(SweepDirectory(twice).results()).value_or(""),
              HasSubstr("4 runs were in two directories with the same "
                        "results and are counted once"));
  // ...and with other results is refused, naming both.
  const std::string edited = dir + "/edited";
  fs::copy(fixed, edited, fs::copy_options::recursive);
  const std::string summary =
      RunDirectory(SweepDirectory(edited).Run("n4-s2")).summary();
  Json changed = ParseJson(ReadFile(summary).value_or("")).value_or(Json());
  changed["final_performance"] = 1234.5;
  ASSERT_TRUE(WriteFileAtomically(summary, DumpJson(changed)).ok());
  PonderResult conflict =
      RunPonder({"compare", "--out=" + dir + "/conflict", fixed, edited}, dir);
  EXPECT_EQ(conflict.exit_code, 2);
  EXPECT_THAT(conflict.output, HasSubstr(fixed + "/runs/n4-s2 and " + edited +
                                         "/runs/n4-s2 are the same run"));

  // An unfinished run is said as the sweep says it.
  fs::remove_all(SweepDirectory(edited).Run("n4-s2"));
  const std::string partial = dir + "/partial";
  PonderResult missing =
      RunPonder({"compare", "--out=" + partial, gumbel, edited}, dir);
  ASSERT_EQ(missing.exit_code, 0) << missing.output;
  EXPECT_THAT(missing.output, HasSubstr("in " + edited + ": 3 n4-s2"));
  EXPECT_THAT(ReadFile(SweepDirectory(partial).results()).value_or(""),
              HasSubstr("**Incomplete:** 7 of 8 runs finished"));
}

TEST(CompareCliTest, RefusesOtherCostsOtherEnvironmentsAndNoSweeps) {
  const std::string dir = FreshDir("compare_refusals");
  const std::string base = dir + "/base";
  const std::string longer = dir + "/longer";
  const std::string mountaincar = dir + "/mountaincar";
  ASSERT_NO_FATAL_FAILURE(RunSweeps(
      dir, {{base, {"--n_mcts=2", "--seeds=1"}},
            {longer, {"--n_mcts=2", "--seeds=1", "--budget=2s"}},
            {mountaincar, {"--n_mcts=2", "--seeds=1", "--env=mountaincar"}}}));
  const std::string out = dir + "/out";
  auto compare = [&](std::vector<std::string> args) {
    args.insert(args.begin(), "compare");
    return RunPonder(args, dir);
  };
  PonderResult budget = compare({"--out=" + out, base, longer});
  EXPECT_EQ(budget.exit_code, 2);
  EXPECT_THAT(budget.output,
              HasSubstr("--budget differs between the sweeps: " + base +
                        " has budget=1s but " + longer + " has budget=2s"));
  PonderResult env = compare({"--out=" + out, base, mountaincar});
  EXPECT_EQ(env.exit_code, 2);
  EXPECT_THAT(env.output, HasSubstr("env=cartpole but " + mountaincar +
                                    " has env=mountaincar"));
  EXPECT_FALSE(fs::exists(out));

  const std::string plain = dir + "/plain";
  fs::create_directories(plain);
  PonderResult no_sweep = compare({"--out=" + out, base, plain});
  EXPECT_EQ(no_sweep.exit_code, 2);
  EXPECT_THAT(no_sweep.output,
              HasSubstr(plain + " holds no sweep.json: not a sweep directory"));
  // The sweeps stay as they are; a folder of something else is not taken.
  PonderResult into_input = compare({"--out=" + base + "/cmp", base, base});
  EXPECT_EQ(into_input.exit_code, 2);
  EXPECT_THAT(into_input.output, HasSubstr("a sweep directory it reads"));
  PonderResult over_sweep = compare({"--out=" + longer, base});
  EXPECT_EQ(over_sweep.exit_code, 2);
  EXPECT_THAT(over_sweep.output, HasSubstr("holds something other than a "
                                           "comparison"));
  PonderResult no_out = compare({base, base});
  EXPECT_EQ(no_out.exit_code, 2);
  EXPECT_THAT(no_out.output, HasSubstr("--out=DIR is required"));
  // One directory is a re-tabulation elsewhere.
  PonderResult one = compare({"--out=" + out, base});
  EXPECT_EQ(one.exit_code, 0) << one.output;
  EXPECT_EQ(Lines(SweepDirectory(out).sweep_csv()).size(), 2u);
}

}  // namespace
}  // namespace ponder
