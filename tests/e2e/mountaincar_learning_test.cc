// MountainCar learns with return value targets and greedy actions (the
// mountaincar-return-greedy preset, docs/reproduction.md): a short
// deterministic run, a real learner and actor, must reach the goal in most
// of its later episodes. A modeled budget makes the
// run the same on every machine and load, so the threshold guards against
// regressions in the search, the training or the targets, not against noise.
#include <algorithm>
#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_split.h"
#include "common/file_util.h"
#include "gtest/gtest.h"
#include "tests/testing/ponder_process.h"

namespace ponder {
namespace {

// The `terminated` column of episodes.csv (MountainCar: the goal).
std::vector<bool> GoalReached(const std::string& episodes_csv) {
  std::vector<std::string> lines =
      absl::StrSplit(episodes_csv, '\n', absl::SkipEmpty());
  std::vector<std::string> header = absl::StrSplit(lines.at(0), ',');
  const auto column = std::find(header.begin(), header.end(), "terminated");
  EXPECT_NE(column, header.end());
  std::vector<bool> reached;
  for (size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> cells = absl::StrSplit(lines[i], ',');
    reached.push_back(cells.at(column - header.begin()) == "1");
  }
  return reached;
}

double Share(const std::vector<bool>& reached, size_t begin, size_t end) {
  int goals = 0;
  for (size_t i = begin; i < end; ++i) goals += reached[i] ? 1 : 0;
  return static_cast<double>(goals) / static_cast<double>(end - begin);
}

TEST(MountainCarLearningTest, ReturnTargetsReachTheGoalInTheLaterEpisodes) {
  const std::string dir = FreshDir("mountaincar_learning");
  PonderResult result = RunPonder(
      {"run", "--env=mountaincar", "--reward=paper", "--n_mcts=32",
       "--budget=2000s", "--budget_kind=modeled", "--value_target=return",
       "--argmax_actions", "--seed=1", "--out=" + dir + "/run"},
      dir);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::vector<bool> reached =
      GoalReached(ReadFile(dir + "/run/episodes.csv").value_or(""));
  // About 100 episodes; on this build the second half reaches the goal in
  // 50 of 52 and the first in 5 of 52.
  ASSERT_GE(reached.size(), 80u);
  const size_t half = reached.size() / 2;
  EXPECT_GE(Share(reached, half, reached.size()), 0.8);
  EXPECT_LT(Share(reached, 0, half), Share(reached, half, reached.size()));
}

}  // namespace
}  // namespace ponder
