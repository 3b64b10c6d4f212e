// `ponder diagnose` end to end: two real short `ponder run`s (CartPole,
// modeled budget, about a second each), then each step of the episodes
// `ponder eval` plays held against a reference search; the same bytes
// again, and every kind of bad input refused.
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/file_util.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testing/ponder_process.h"

namespace ponder {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A CSV of numbers as rows of column -> value.
std::vector<std::map<std::string, double>> ReadCsv(const std::string& path) {
  const std::string text = ReadFile(path).value_or("");
  const std::vector<std::string> lines =
      absl::StrSplit(text, '\n', absl::SkipEmpty());
  std::vector<std::map<std::string, double>> rows;
  if (lines.empty()) return rows;
  const std::vector<std::string> header = absl::StrSplit(lines[0], ',');
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> cells = absl::StrSplit(lines[i], ',');
    EXPECT_EQ(cells.size(), header.size()) << lines[i];
    std::map<std::string, double> row;
    for (size_t c = 0; c < header.size() && c < cells.size(); ++c) {
      double value = NAN;
      if (absl::SimpleAtod(cells[c], &value)) row[header[c]] = value;
    }
    rows.push_back(row);
  }
  return rows;
}

class DiagnoseCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(FreshDir("diagnose_cli"));
  }
  static void TearDownTestSuite() { delete dir_; }

  // A short run, only read, made by the first test of this process that
  // asks for it (each test runs in a process of its own): "sampled" samples
  // its actions from pi, "argmax" takes the most visited.
  static std::string Run(const std::string& name) {
    const std::string run = *dir_ + "/" + name;
    if (fs::exists(run + "/summary.json")) return run;
    std::vector<std::string> args = {
        "run",          "--env=cartpole",        "--n_mcts=4",
        "--budget=40s", "--budget_kind=modeled", "--cost_profile=paper2019",
        "--out=" + run};
    if (name == "argmax") {
      args.insert(args.end(), {"--seed=4", "--argmax_actions"});
    } else {
      args.push_back("--seed=3");
    }
    const PonderResult result = RunPonder(args, *dir_);
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return run;
  }
  static PonderResult Ponder(const std::vector<std::string>& args) {
    return RunPonder(args, *dir_);
  }

  static std::string* dir_;
};

std::string* DiagnoseCliTest::dir_ = nullptr;

TEST_F(DiagnoseCliTest, OneRowPerStepEvalPlaysWithBoundedMeasures) {
  const std::string eval = *dir_ + "/eval";
  ASSERT_EQ(Ponder({"eval", "--run=" + Run("sampled"), "--episodes=3",
                    "--out=" + eval})
                .exit_code,
            0);
  const std::string csv = *dir_ + "/rows/d.csv";
  const PonderResult result =
      Ponder({"diagnose", "--run=" + Run("sampled"), "--episodes=3",
              "--reference_traces=32", "--out=" + csv});
  ASSERT_EQ(result.exit_code, 0) << result.output;

  std::vector<int> steps_per_episode(3, 0);
  int left_most_visited = 0;
  const auto rows = ReadCsv(csv);
  for (const auto& row : rows) {
    left_most_visited += row.at("action_is_most_visited") == 0 ? 1 : 0;
    const int episode = static_cast<int>(row.at("episode"));
    ASSERT_GE(episode, 0);
    ASSERT_LT(episode, 3);
    EXPECT_EQ(row.at("step"), steps_per_episode[episode]++);
    EXPECT_EQ(row.at("traces"), 4);  // the run's fixed rule
    for (const char* entropy :
         {"prior_entropy", "target_entropy", "reference_entropy"}) {
      EXPECT_GE(row.at(entropy), 0.0) << entropy;
      EXPECT_LE(row.at(entropy), std::log(2.0)) << entropy;
    }
    for (const char* distance : {"target_tv", "prior_tv"}) {
      EXPECT_GE(row.at(distance), 0.0) << distance;
      EXPECT_LE(row.at(distance), 1.0) << distance;
    }
    if (row.at("action") == row.at("most_visited")) {
      EXPECT_EQ(row.at("action_is_most_visited"), 1);
    }
  }
  // Sampled from pi, an action now and then is not the most visited (see
  // ArgmaxActionsAreAlwaysTheMostVisited).
  EXPECT_GT(left_most_visited, 0);
  // As many steps as `ponder eval` plays in its first episodes.
  const auto episodes = ReadCsv(eval + "/eval.csv");
  ASSERT_EQ(episodes.size(), 3u);
  for (int e = 0; e < 3; ++e) {
    EXPECT_EQ(steps_per_episode[e], episodes[e].at("steps")) << e;
  }
  // The summary printed is the one written beside the CSV.
  const std::string summary = ReadFile(*dir_ + "/rows/d.md").value_or("");
  EXPECT_THAT(summary, HasSubstr("| all | " + absl::StrCat(rows.size())));
  EXPECT_THAT(result.output, HasSubstr(summary));

  // The same bytes again, by default into the run directory.
  const std::string copy = *dir_ + "/copy";
  fs::copy(Run("sampled"), copy, fs::copy_options::recursive);
  ASSERT_EQ(Ponder({"diagnose", "--run=" + copy, "--episodes=3",
                    "--reference_traces=32"})
                .exit_code,
            0);
  EXPECT_EQ(ReadFile(copy + "/diagnostics.csv").value_or("a"),
            ReadFile(csv).value_or("b"));
}

// Argmax actions with the fixed rule take the most visited action.
TEST_F(DiagnoseCliTest, ArgmaxActionsAreAlwaysTheMostVisited) {
  const std::string csv = *dir_ + "/argmax.csv";
  ASSERT_EQ(Ponder({"diagnose", "--run=" + Run("argmax"), "--episodes=2",
                    "--reference_traces=8", "--out=" + csv})
                .exit_code,
            0);
  const auto rows = ReadCsv(csv);
  ASSERT_FALSE(rows.empty());
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("action_is_most_visited"), 1) << row.at("step");
  }
}

TEST_F(DiagnoseCliTest, BadInputIsRefusedNamingWhatIsWrong) {
  const std::string not_ended = *dir_ + "/not-ended";
  fs::copy(Run("sampled"), not_ended, fs::copy_options::recursive);
  fs::remove(not_ended + "/summary.json");
  const std::string blocker = *dir_ + "/a-file";
  ASSERT_TRUE(WriteFileAtomically(blocker, "x").ok());
  const std::string run = "--run=" + Run("sampled");
  const struct {
    std::vector<std::string> flags;
    int exit_code;
    std::string says;
  } cases[] = {
      {{}, 2, "--run must name a run directory"},
      {{run, "--episodes=0"}, 2, "--episodes must be an integer >= 1"},
      {{run, "--reference_traces=0"}, 2, "--reference_traces must be >= 1"},
      {{run, "--n_mcts=2"}, 2, "unknown flag --n_mcts"},
      {{"--run=" + *dir_ + "/nowhere"}, 1, "is not a run directory"},
      {{"--run=" + not_ended}, 1, "has not ended (no summary.json)"},
      {{run, "--checkpoint=t7"}, 1, "has no checkpoint 't7'"},
      {{run, "--episodes=1", "--reference_traces=1",
        "--out=" + blocker + "/d.csv"},
       1,
       blocker},
  };
  for (const auto& bad : cases) {
    std::vector<std::string> args = {"diagnose"};
    args.insert(args.end(), bad.flags.begin(), bad.flags.end());
    const PonderResult result = Ponder(args);
    EXPECT_EQ(result.exit_code, bad.exit_code) << result.output;
    EXPECT_THAT(result.output, HasSubstr(bad.says));
  }
}

}  // namespace
}  // namespace ponder
