// What the learner believes of an actor's samples, with real processes over
// real sockets: honest actors of every environment and value target are
// never refused by the checks of meaning (transport/validation.h), and an
// episode longer than one message travels in parts and counts once.
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "actor/actor_process.h"
#include "common/experiment_config.h"
#include "common/experiment_settings.h"
#include "gtest/gtest.h"
#include "tests/e2e/cluster.h"

namespace ponder {
namespace {

double Number(const Json& json, const JsonPath& path) {
  absl::StatusOr<double> value = JsonGet<double>(json, path);
  EXPECT_TRUE(value.ok()) << value.status();
  return value.value_or(0.0);
}

// episodes.csv's "length" column.
std::vector<int> Lengths(const std::string& csv) {
  std::vector<std::string> lines = absl::StrSplit(csv, '\n', absl::SkipEmpty());
  std::vector<int> lengths;
  if (lines.empty()) return lengths;
  const std::vector<std::string> header = absl::StrSplit(lines[0], ',');
  size_t column = 0;
  while (column < header.size() && header[column] != "length") ++column;
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> fields = absl::StrSplit(lines[i], ',');
    lengths.push_back(std::stoi(fields.at(column)));
  }
  return lengths;
}

void ExpectNothingRefused(const Cluster& cluster) {
  const Json summary = cluster.ReadJson("summary.json");
  EXPECT_GT(Number(summary, "episodes"), 0);
  EXPECT_EQ(Number(summary, "bad_messages"), 0) << cluster.LearnerLog();
  EXPECT_EQ(Number(summary, "samples_received"), Number(summary, "real_steps"));
  EXPECT_EQ(cluster.LearnerLog().find("dropped a bad message"),
            std::string::npos)
      << cluster.LearnerLog();
}

TEST(EpisodeMeaningTest, HonestActorsAreNeverRefused) {
  const std::vector<std::vector<std::string>> setups = {
      {"--env=cartpole"},
      {"--env=cartpole", "--value_target=return"},
      {"--env=mountaincar"},
      {"--env=mountaincar", "--reward=classic", "--value_target=return"},
      {"--env=racecar"},
  };
  for (size_t i = 0; i < setups.size(); ++i) {
    const std::vector<std::string>& setup = setups[i];
    SCOPED_TRACE(absl::StrJoin(setup, " "));
    Cluster cluster(absl::StrCat("honest_", i));
    std::vector<std::string> learner = {"--actors=1", "--budget=2s",
                                        "--n_mcts=4"};
    learner.insert(learner.end(), setup.begin(), setup.end());
    cluster.StartLearner(learner);
    std::vector<std::string> actor = {"--n_mcts=4"};
    actor.insert(actor.end(), setup.begin(), setup.end());
    cluster.StartActor(actor);
    ASSERT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
    EXPECT_EQ(cluster.WaitActor(0), 0) << cluster.ActorLog(0);
    ExpectNothingRefused(cluster);
  }
}

// A real learner and an actor in this process, whose samples per message are
// lowered (not a flag) so that a 300-step episode needs 5 parts.
TEST(EpisodeMeaningTest, ALongEpisodeTravelsInPartsAndCountsOnce) {
  ExperimentConfig config;
  config.env = {"mountaincar", {{"reward", "classic"}, {"time_limit", "300"}}};
  config.n_mcts = 2;
  config.budget_seconds = 3;
  Cluster cluster("episode_parts");
  cluster.StartLearner(ToFlagArgs(config));
  ActorOptions options;
  options.connect = cluster.endpoint();
  options.max_part_samples = 64;
  const absl::Status played = RunActor(config, options, [] { return false; });
  EXPECT_TRUE(played.ok()) << played;
  ASSERT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
  ExpectNothingRefused(cluster);
  // Each episode's row has the length of all its parts: 300 steps unless
  // the car reached the goal; never a part's 64 or less.
  const std::vector<int> lengths = Lengths(cluster.ReadText("episodes.csv"));
  ASSERT_FALSE(lengths.empty());
  EXPECT_EQ(lengths.front(), 300);
  for (int length : lengths) EXPECT_GT(length, 64);
}

}  // namespace
}  // namespace ponder
