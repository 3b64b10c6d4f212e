// `ponder eval` end to end: one real short `ponder run` (CartPole, modeled
// budget, about a second), then its network played again with search and
// with the raw policy, and every kind of bad input refused; a short RaceCar
// run's poses and the figure of its paths.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/file_util.h"
#include "common/json.h"
#include "common/seed_mix.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "rundir/run_reader.h"
#include "tests/testing/ponder_process.h"

namespace ponder {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// eval.csv as rows of column -> cell (no cell of these runs is quoted).
std::vector<std::map<std::string, std::string>> ReadEvalCsv(
    const std::string& path) {
  const std::string text = ReadFile(path).value_or("");
  std::vector<std::string> lines =
      absl::StrSplit(text, '\n', absl::SkipEmpty());
  std::vector<std::map<std::string, std::string>> rows;
  if (lines.empty()) return rows;
  const std::vector<std::string> header = absl::StrSplit(lines[0], ',');
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> cells = absl::StrSplit(lines[i], ',');
    EXPECT_EQ(cells.size(), header.size()) << lines[i];
    std::map<std::string, std::string> row;
    for (size_t c = 0; c < header.size() && c < cells.size(); ++c) {
      row[header[c]] = cells[c];
    }
    rows.push_back(row);
  }
  return rows;
}

double Number(const std::string& text) {
  double value = NAN;
  EXPECT_TRUE(absl::SimpleAtod(text, &value)) << text;
  return value;
}

class EvalCliTest : public ::testing::Test {
 protected:
  // One run for the whole suite: its network is only read.
  static void SetUpTestSuite() {
    dir_ = new std::string(FreshDir("eval_cli"));
    run_ = new std::string(*dir_ + "/run");
    const PonderResult result =
        RunPonder({"run", "--env=cartpole", "--n_mcts=4", "--seed=3",
                   "--budget_kind=modeled", "--cost_profile=paper2019",
                   "--budget=60s", "--checkpoint_every=20s", "--out=" + *run_},
                  *dir_);
    ASSERT_EQ(result.exit_code, 0) << result.output;
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete run_;
  }

  // A copy of the run to spoil.
  static std::string CopyOfRun(const std::string& name) {
    const std::string copy = *dir_ + "/" + name;
    fs::remove_all(copy);
    fs::copy(*run_, copy, fs::copy_options::recursive);
    return copy;
  }

  static PonderResult Eval(const std::vector<std::string>& flags) {
    std::vector<std::string> args = {"eval"};
    args.insert(args.end(), flags.begin(), flags.end());
    return RunPonder(args, *dir_);
  }

  static std::string* dir_;
  static std::string* run_;
};

std::string* EvalCliTest::dir_ = nullptr;
std::string* EvalCliTest::run_ = nullptr;

// One test for what works, one for what is refused: each test process makes
// the run again.
TEST_F(EvalCliTest, PlaysTheNetworkWithSearchAndTheRawPolicy) {
  {
    SCOPED_TRACE("a row per episode, and their mean printed");
    const std::string out = *dir_ + "/search";
    const PonderResult result =
        Eval({"--run=" + *run_, "--episodes=6", "--out=" + out});
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const auto rows = ReadEvalCsv(out + "/eval.csv");
    ASSERT_EQ(rows.size(), 6u);
    std::vector<double> returns;
    std::set<std::string> seeds;
    for (size_t i = 0; i < rows.size(); ++i) {
      const auto& row = rows[i];
      EXPECT_EQ(row.at("episode"), absl::StrCat(i));
      EXPECT_EQ(row.at("checkpoint"), "final");
      EXPECT_EQ(row.at("env"), "cartpole");
      EXPECT_EQ(row.at("n_mcts"), "4");  // the run's own
      EXPECT_EQ(row.at("planning"), "fixed");
      EXPECT_EQ(row.at("actions"), "sample");
      // CartPole earns 1 per step; every step searched n_mcts traces.
      EXPECT_EQ(row.at("return"), row.at("steps"));
      EXPECT_EQ(Number(row.at("traces")), 4 * Number(row.at("steps")));
      returns.push_back(Number(row.at("return")));
      seeds.insert(row.at("seed"));
    }
    EXPECT_EQ(seeds.size(), rows.size());
    double mean = 0.0;
    for (double r : returns) mean += r / returns.size();
    double squares = 0.0;
    for (double r : returns) squares += (r - mean) * (r - mean);
    const double se =
        std::sqrt(squares / (returns.size() - 1) / returns.size());
    std::smatch printed;
    const std::regex line(
        R"(return (-?[0-9.]+) \+- ([0-9.]+) \(mean \+- s\.e\.\))");
    ASSERT_TRUE(std::regex_search(result.output, printed, line))
        << result.output;
    EXPECT_NEAR(Number(printed[1].str()), mean, 0.005);
    EXPECT_NEAR(Number(printed[2].str()), se, 0.005);

    // The evaluation's seeds are none of those training reset with (actor
    // slot 0 of this one-actor run: MixSeed(seed, 1) + episode).
    absl::StatusOr<RunSummary> summary = ReadRunSummary(*run_);
    ASSERT_TRUE(summary.ok()) << summary.status();
    const uint64_t trained_first = MixSeed(3, 1);
    for (const std::string& text : seeds) {
      uint64_t seed = 0;
      ASSERT_TRUE(absl::SimpleAtoi(text, &seed)) << text;
      EXPECT_GE(seed - trained_first,
                static_cast<uint64_t>(summary->episodes +
                                      summary->unfinished_episodes))
          << seed;
    }
  }
  {
    SCOPED_TRACE("the same file again");
    const std::string a = *dir_ + "/same-a";
    const std::string b = *dir_ + "/same-b";
    // --checkpoint=final names the default, the final network.
    for (const auto& [out, checkpoint] :
         {std::pair{a, "--checkpoint="}, std::pair{b, "--checkpoint=final"}}) {
      const PonderResult result =
          Eval({"--run=" + *run_, "--episodes=4", "--n_mcts=6", "--out=" + out,
                checkpoint});
      ASSERT_EQ(result.exit_code, 0) << result.output;
    }
    const std::string first = ReadFile(a + "/eval.csv").value_or("a");
    EXPECT_EQ(first, ReadFile(b + "/eval.csv").value_or("b"));
    // The first episodes of a longer evaluation are the same episodes.
    const std::string c = *dir_ + "/same-c";
    ASSERT_EQ(
        Eval({"--run=" + *run_, "--episodes=5", "--n_mcts=6", "--out=" + c})
            .exit_code,
        0);
    EXPECT_TRUE(ReadFile(c + "/eval.csv").value_or("").starts_with(first));
  }
  {
    SCOPED_TRACE("the raw policy");
    const std::string raw = *dir_ + "/raw";
    const std::string search = *dir_ + "/raw-search";
    const PonderResult result =
        Eval({"--run=" + *run_, "--episodes=3", "--n_mcts=0", "--out=" + raw});
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_THAT(result.output, HasSubstr("raw policy"));
    ASSERT_EQ(
        Eval({"--run=" + *run_, "--episodes=3", "--out=" + search}).exit_code,
        0);
    const auto raw_rows = ReadEvalCsv(raw + "/eval.csv");
    const auto search_rows = ReadEvalCsv(search + "/eval.csv");
    ASSERT_EQ(raw_rows.size(), 3u);
    ASSERT_EQ(search_rows.size(), 3u);
    for (size_t i = 0; i < raw_rows.size(); ++i) {
      EXPECT_EQ(raw_rows[i].at("n_mcts"), "0");
      EXPECT_EQ(raw_rows[i].at("planning"), "none");
      EXPECT_EQ(raw_rows[i].at("actions"), "argmax");
      EXPECT_EQ(raw_rows[i].at("traces"), "0");
      EXPECT_GE(Number(raw_rows[i].at("steps")), 1);
      EXPECT_EQ(raw_rows[i].at("seed"), search_rows[i].at("seed"));
    }
    // Greedy and without search: the same again.
    ASSERT_EQ(Eval({"--run=" + *run_, "--episodes=3", "--n_mcts=0",
                    "--out=" + search})
                  .exit_code,
              0);
    EXPECT_EQ(ReadFile(raw + "/eval.csv").value_or("a"),
              ReadFile(search + "/eval.csv").value_or("b"));
  }
  {
    SCOPED_TRACE("an intermediate checkpoint, into the run directory");
    const std::string run = CopyOfRun("checkpoint");
    const PonderResult result =
        Eval({"--run=" + run, "--checkpoint=t20", "--episodes=2"});
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const auto rows = ReadEvalCsv(run + "/eval.csv");
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0].at("checkpoint"), "t20");
  }
}

TEST_F(EvalCliTest, BadInputIsRefusedNamingWhatIsWrong) {
  const std::string empty = *dir_ + "/empty";
  fs::create_directories(empty);
  const std::string no_network = CopyOfRun("no-network");
  fs::remove(no_network + "/checkpoint.bin");
  const std::string not_ended = CopyOfRun("not-ended");
  fs::remove(not_ended + "/summary.json");

  // The settings as this build reads them, but another build's hash.
  const std::string other_hash = CopyOfRun("other-hash");
  absl::StatusOr<Json> config =
      ParseJson(ReadFile(other_hash + "/config.json").value_or(""));
  ASSERT_TRUE(config.ok()) << config.status();
  (*config)["settings_hash"] = "0123456789abcdef";
  ASSERT_TRUE(
      WriteFileAtomically(other_hash + "/config.json", DumpJson(*config)).ok());

  // An environment this build makes with other sizes than the network's,
  // under settings that hash as recorded.
  const std::string other_env = CopyOfRun("other-env");
  config = ParseJson(ReadFile(other_env + "/config.json").value_or(""));
  ASSERT_TRUE(config.ok()) << config.status();
  (*config)["settings"]["env"] = "mountaincar";
  ASSERT_TRUE(
      WriteFileAtomically(other_env + "/config.json", DumpJson(*config)).ok());
  absl::StatusOr<ExperimentConfig> read = ReadRunConfig(other_env);
  ASSERT_TRUE(read.ok()) << read.status();
  (*config)["settings_hash"] =
      absl::StrCat(absl::Hex(read->SettingsHash(), absl::kZeroPad16));
  ASSERT_TRUE(
      WriteFileAtomically(other_env + "/config.json", DumpJson(*config)).ok());

  const struct {
    std::vector<std::string> flags;
    int exit_code;
    std::string says;
  } cases[] = {
      {{}, 2, "--run must name a run directory"},
      {{"--run=" + *run_, "--episodes=0"}, 2, "--episodes must be >= 1"},
      {{"--run=" + *run_, "--n_mcts=-1"}, 2, "--n_mcts must be an integer"},
      {{"--run=" + *run_, "--n_mcts=many"}, 2, "--n_mcts must be an integer"},
      {{"--run=" + *dir_ + "/nowhere"}, 1, "is not a run directory"},
      {{"--run=" + empty}, 1, "is not a run directory"},
      {{"--run=" + no_network}, 1, "has no final network (checkpoint.bin)"},
      {{"--run=" + *run_, "--checkpoint=t7"},
       1,
       "has no checkpoint 't7'; its intermediate checkpoints: t20, t40, t60"},
      {{"--run=" + not_ended}, 1, "has not ended (no summary.json)"},
      {{"--run=" + other_hash}, 1, "records settings hash 0123456789abcdef"},
      {{"--run=" + other_env},
       1,
       "is 4-256x2-2 but mountaincar as this build makes it needs "
       "2-256x2-3"},
  };
  for (const auto& bad : cases) {
    std::vector<std::string> flags = bad.flags;
    flags.push_back("--out=" + *dir_ + "/refused");
    const PonderResult result = Eval(flags);
    EXPECT_EQ(result.exit_code, bad.exit_code) << result.output;
    EXPECT_THAT(result.output, HasSubstr(bad.says));
  }
  EXPECT_FALSE(fs::exists(*dir_ + "/refused/eval.csv"));
}

bool HaveMatplotlib() {
  return std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") ==
         0;
}

// RaceCar's episodes also leave the car's pose at every state, and the
// figure of the paths.
TEST(EvalRaceCarTest, WritesThePosesAndTheFigureOfThePaths) {
  const std::string dir = FreshDir("eval_racecar");
  const std::string run = dir + "/run";
  PonderResult result =
      RunPonder({"run", "--env=racecar", "--n_mcts=2", "--seed=1",
                 "--budget_kind=modeled", "--cost_profile=paper2019",
                 "--budget=40s", "--out=" + run},
                dir);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  result = RunPonder({"eval", "--run=" + run, "--episodes=2"}, dir);
  const bool figure = HaveMatplotlib();
  ASSERT_EQ(result.exit_code, figure ? 0 : 1) << result.output;
  const auto rows = ReadEvalCsv(run + "/eval.csv");
  ASSERT_EQ(rows.size(), 2u);
  const std::string steps = ReadFile(run + "/eval_steps.csv").value_or("");
  EXPECT_TRUE(steps.starts_with("episode,t,x,y,yaw,ball_x,ball_y\n"))
      << steps.substr(0, 80);
  // A state after the reset and after each step.
  EXPECT_EQ(
      std::count(steps.begin(), steps.end(), '\n'),
      1 + Number(rows[0].at("steps")) + 1 + Number(rows[1].at("steps")) + 1);
  if (!figure) {
    GTEST_SKIP() << "matplotlib is missing for /usr/bin/python3 "
                    "(apt-get install python3-matplotlib)";
  }
  for (const char* extension : {".png", ".svg"}) {
    const std::string path = run + "/eval_paths" + std::string(extension);
    EXPECT_TRUE(fs::exists(path) && fs::file_size(path) > 0) << path;
  }
}

}  // namespace
}  // namespace ponder
