// What the learner believes of an actor's samples, with real processes over
// real sockets: honest actors of every environment and value target are
// never refused by the checks of meaning (transport/validation.h), and an
// episode longer than one message travels in parts and counts once.
#include <string>
#include <vector>
#include <zmq.hpp>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "actor/actor_process.h"
#include "gtest/gtest.h"
#include "proto/ponder.pb.h"
#include "settings/experiment_config.h"
#include "settings/experiment_settings.h"
#include "tests/e2e/cluster.h"

namespace ponder {
namespace {

// A number of summary.json, -1 if missing.
double Number(const Json& summary, const char* name) {
  return JsonGet<double>(summary, name).value_or(-1.0);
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

// A flood of bad messages is counted in full but logged in a few lines
// (common/rate_limited_log.h), and the run goes on.
TEST(EpisodeMeaningTest, AFloodOfBadMessagesIsCountedNotLogged) {
  Cluster cluster("flood");
  cluster.StartLearner({"--actors=1", "--budget=2s"});
  zmq::context_t context;
  zmq::socket_t raw(context, zmq::socket_type::dealer);
  raw.set(zmq::sockopt::linger, 0);
  raw.connect(cluster.endpoint());
  constexpr int kFlood = 2000;
  for (int i = 0; i < kFlood; ++i) {
    raw.send(zmq::str_buffer("\x07 not a protocol buffer"));
  }
  // A ping answered after the flood: the learner has read all of it.
  proto::Envelope ping;
  ping.set_protocol_version(proto::PROTOCOL_VERSION_CURRENT);
  ping.mutable_ping()->set_nonce(7);
  raw.send(zmq::buffer(ping.SerializeAsString()));
  raw.set(zmq::sockopt::rcvtimeo, 20000);
  zmq::message_t reply;
  ASSERT_TRUE(raw.recv(reply));
  cluster.StartActor({});
  ASSERT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
  EXPECT_EQ(cluster.WaitActor(0), 0) << cluster.ActorLog(0);
  EXPECT_EQ(Number(cluster.ReadJson("summary.json"), "bad_messages"), kFlood);
  const std::string log = cluster.LearnerLog();
  int lines = 0;
  for (size_t at = log.find("dropped a bad message"); at != std::string::npos;
       at = log.find("dropped a bad message", at + 1)) {
    ++lines;
  }
  EXPECT_GE(lines, 1);
  EXPECT_LE(lines, 10) << log;
}

}  // namespace
}  // namespace ponder
