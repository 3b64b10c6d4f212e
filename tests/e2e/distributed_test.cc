// The learner and actors as real processes over real sockets: runs finish,
// every actor's samples arrive, weights advance, each process's ledger adds
// up, the deadline holds, mismatched actors are refused and bad messages are
// counted and dropped.
#include <signal.h>

#include <set>
#include <string>
#include <vector>
#include <zmq.hpp>

#include "absl/strings/numbers.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "absl/time/clock.h"
#include "gtest/gtest.h"
#include "proto/ponder.pb.h"
#include "settings/experiment_config.h"
#include "tests/e2e/cluster.h"

namespace ponder {
namespace {

double Number(const Json& json, const JsonPath& path) {
  absl::StatusOr<double> value = JsonGet<double>(json, path);
  EXPECT_TRUE(value.ok()) << value.status();
  return value.value_or(0.0);
}

std::string Text(const Json& json, const JsonPath& path) {
  absl::StatusOr<std::string> value = JsonGet<std::string>(json, path);
  EXPECT_TRUE(value.ok()) << value.status();
  return value.value_or("");
}

// Every process's categories sum to its total, in both clocks; returns the
// process names.
std::set<std::string> CheckLedgers(const Json& budget) {
  std::set<std::string> names;
  absl::StatusOr<const Json*> processes = JsonGetArray(budget, "processes");
  EXPECT_TRUE(processes.ok()) << processes.status();
  if (!processes.ok()) return names;
  for (const Json& process : **processes) {
    names.insert(Text(process, "name"));
    for (const char* clock : {"wall", "cpu"}) {
      double sum = 0.0;
      for (const char* category :
           {"plan", "act", "learn", "messaging", "waiting", "other"}) {
        EXPECT_GE(Number(process, {clock, category}), 0.0) << category;
        sum += Number(process, {clock, category});
      }
      EXPECT_NEAR(sum, Number(process, {clock, "total"}), 1e-6)
          << Text(process, "name") << " " << clock;
    }
    // A process's wall ledger spans the budget it took part in.
    EXPECT_GT(Number(process, {"wall", "total"}), 0.0);
  }
  return names;
}

// The actors named in episodes.csv.
std::set<std::string> ActorsWithEpisodes(const std::string& csv) {
  std::set<std::string> actors;
  std::vector<std::string> lines = absl::StrSplit(csv, '\n', absl::SkipEmpty());
  for (size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> fields = absl::StrSplit(lines[i], ',');
    if (fields.size() > 1) actors.insert(fields[1]);
  }
  return actors;
}

void RunTwoActors(const std::string& name, const std::string& schedule) {
  Cluster cluster(name);
  cluster.StartLearner(
      // Weights every 5 updates, so that even a slow (sanitizer) build
      // publishes several within the 3 s.
      {"--actors=2", "--budget=3s", "--schedule=" + schedule, "--n_mcts=4",
       "--publish_every=5"});
  cluster.StartActor({"--n_mcts=4"});
  cluster.StartActor({"--n_mcts=4"});
  ASSERT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
  EXPECT_EQ(cluster.WaitActor(0), 0) << cluster.ActorLog(0);
  EXPECT_EQ(cluster.WaitActor(1), 0) << cluster.ActorLog(1);

  Json summary = cluster.ReadJson("summary.json");
  EXPECT_TRUE(JsonGet<bool>(summary, "finished").value());
  EXPECT_EQ(Text(summary, "schedule"), schedule);
  EXPECT_GT(Number(summary, "episodes"), 0);
  EXPECT_GT(Number(summary, "updates"), 0);
  EXPECT_GT(Number(summary, "weights_version"), 1);
  EXPECT_EQ(Number(summary, "bad_messages"), 0);
  EXPECT_EQ(Number(summary, "samples_received"), Number(summary, "real_steps"));
  EXPECT_EQ(ActorsWithEpisodes(cluster.ReadText("episodes.csv")),
            (std::set<std::string>{"actor-0", "actor-1"}));

  Json budget = cluster.ReadJson("budget.json");
  EXPECT_EQ(CheckLedgers(budget),
            (std::set<std::string>{"learner", "actor-0", "actor-1"}));
  const double overshoot = Number(budget, "overshoot_s");
  EXPECT_GE(overshoot, 0.0);
  EXPECT_LT(overshoot, 2.0);  // generous: the machine is shared
  std::printf(
      "%s: %g episodes, %g updates, weights version %g, overshoot "
      "%.3f s\n",
      schedule.c_str(), Number(summary, "episodes"), Number(summary, "updates"),
      Number(summary, "weights_version"), overshoot);
  // Progress ends in "done".
  EXPECT_EQ(Text(cluster.ReadJson("progress.json"), "state"), "done");
  EXPECT_FALSE(cluster.ReadText("checkpoint.bin").empty());
}

TEST(DistributedTest, SyncRunWithTwoActorsFinishes) {
  RunTwoActors("sync_two", "sync");
}

TEST(DistributedTest, AsyncRunWithTwoActorsFinishes) {
  RunTwoActors("async_two", "async");
}

TEST(DistributedTest, LearnerOnAnyPortPublishesTheEndpointItGot) {
  Cluster cluster("any_port");
  cluster.StartLearner({"--actors=1", "--budget=1s", "--n_mcts=4"});
  // One line naming the port the system picked.
  const std::string published = cluster.ReadText("endpoint");
  EXPECT_EQ(published, cluster.endpoint() + "\n");
  absl::string_view port_text = cluster.endpoint();
  ASSERT_TRUE(absl::ConsumePrefix(&port_text, "tcp://127.0.0.1:")) << published;
  int port = 0;
  EXPECT_TRUE(absl::SimpleAtoi(port_text, &port)) << published;
  EXPECT_GT(port, 0);
  cluster.StartActor({"--n_mcts=4"});
  ASSERT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
  EXPECT_EQ(cluster.WaitActor(0), 0) << cluster.ActorLog(0);
  EXPECT_EQ(cluster.ReadJson("summary.json")["finished"], true);
}

TEST(DistributedTest, CpuBudgetChargesEveryProcess) {
  Cluster cluster("cpu");
  // An actor that starts before its learner waits for it (at an endpoint
  // known in advance, as in compose or Kubernetes).
  cluster.UseEndpoint(cluster.IpcEndpoint());
  cluster.StartActor({});
  absl::SleepFor(absl::Seconds(1));
  cluster.StartLearner({"--actors=1", "--budget=2s", "--budget_kind=cpu"});
  ASSERT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
  EXPECT_EQ(cluster.WaitActor(0), 0) << cluster.ActorLog(0);
  Json budget = cluster.ReadJson("budget.json");
  CheckLedgers(budget);
  EXPECT_EQ(Text(budget, "kind"), "cpu");
  // The budget's use is the CPU of all processes together.
  EXPECT_NEAR(Number(budget, "elapsed_s"),
              Number(budget, {"total", "cpu", "total"}), 0.2);
  EXPECT_GE(Number(budget, "elapsed_s"), 2.0);
}

// Without keys the actor is a stranger: its refusal names no setting (an
// oracle of the run's settings), the learner's log does.
TEST(DistributedTest, MismatchedActorIsRefusedAndTheLogNamesTheSetting) {
  Cluster cluster("mismatch");
  cluster.StartLearner({"--actors=1", "--budget=60s", "--n_mcts=8"});
  const int actor = cluster.StartActor({"--n_mcts=16"});
  EXPECT_EQ(cluster.WaitActor(actor), 1);
  const std::string log = cluster.ActorLog(actor);
  EXPECT_NE(log.find("refused"), std::string::npos) << log;
  EXPECT_EQ(log.find("n_mcts"), std::string::npos) << log;
  EXPECT_NE(cluster.LearnerLog().find("n_mcts differs"), std::string::npos)
      << cluster.LearnerLog();
  // SIGTERM ends the learner cleanly, with its report written.
  cluster.learner().Signal(SIGTERM);
  EXPECT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
  Json summary = cluster.ReadJson("summary.json");
  EXPECT_FALSE(JsonGet<bool>(summary, "finished").value());
}

TEST(DistributedTest, ActorGivesUpOnASilentLearner) {
  Cluster cluster("silent");
  cluster.StartLearner({"--actors=1", "--budget=60s"});
  const int actor = cluster.StartActor({"--learner_timeout=2s"});
  // Once the run is under way, the learner vanishes without a word.
  for (int i = 0; i < 300; ++i) {
    // The learner may be replacing the file: read quietly.
    absl::StatusOr<Json> progress =
        ParseJson(cluster.ReadText("progress.json"));
    if (progress.ok() &&
        JsonGet<std::string>(*progress, "state").value_or("") == "running") {
      break;
    }
    absl::SleepFor(absl::Milliseconds(100));
  }
  cluster.learner().Signal(SIGKILL);
  EXPECT_EQ(cluster.WaitActor(actor), 1);
  const std::string log = cluster.ActorLog(actor);
  EXPECT_NE(log.find("silent"), std::string::npos) << log;
}

std::string Encode(const proto::Envelope& envelope) {
  return envelope.SerializeAsString();
}

proto::Envelope Current() {
  proto::Envelope envelope;
  envelope.set_protocol_version(proto::PROTOCOL_VERSION_CURRENT);
  return envelope;
}

TEST(DistributedTest, BadMessagesAreCountedAndDropped) {
  Cluster cluster("bad_messages");
  cluster.StartLearner({"--actors=1", "--budget=2s"});
  zmq::context_t context;
  zmq::socket_t raw(context, zmq::socket_type::dealer);
  raw.set(zmq::sockopt::linger, 0);
  raw.connect(cluster.endpoint());

  std::vector<std::string> bad;
  bad.push_back("\x07 not a protocol buffer");
  proto::Envelope wrong_version = Current();
  wrong_version.set_protocol_version(static_cast<proto::ProtocolVersion>(7));
  wrong_version.mutable_ping()->set_nonce(1);
  bad.push_back(Encode(wrong_version));
  bad.push_back(Encode(Current()));  // no body
  proto::Envelope oversized = Current();
  oversized.mutable_hello()->set_actor_name(std::string(600 * 1024, 'x'));
  bad.push_back(Encode(oversized));
  proto::Envelope stranger = Current();  // samples before any Hello
  stranger.mutable_sample_batch()->set_sequence(1);
  bad.push_back(Encode(stranger));
  for (const std::string& message : bad) raw.send(zmq::buffer(message));
  // Two frames where one is expected.
  raw.send(zmq::str_buffer("a"), zmq::send_flags::sndmore);
  raw.send(zmq::str_buffer("b"));
  // A welcomed peer sending samples of the wrong size.
  proto::Envelope hello = Current();
  ExperimentConfig defaults;
  hello.mutable_hello()->set_actor_name("raw");
  hello.mutable_hello()->set_settings_hash(defaults.SettingsHash());
  raw.send(zmq::buffer(Encode(hello)));
  proto::Envelope wrong_size = Current();
  proto::SampleBatch* batch = wrong_size.mutable_sample_batch();
  batch->set_sequence(1);
  batch->add_samples()->add_observation(1.0f);  // cartpole has 4
  batch->mutable_result()->set_length(1);
  raw.send(zmq::buffer(Encode(wrong_size)));
  // A Hello of another protocol version is refused, saying why.
  proto::Envelope future_hello = hello;
  future_hello.set_protocol_version(static_cast<proto::ProtocolVersion>(99));
  raw.send(zmq::buffer(Encode(future_hello)));
  const int bad_count = static_cast<int>(bad.size()) + 3;

  // The learner still answers.
  proto::Envelope ping = Current();
  ping.mutable_ping()->set_nonce(42);
  raw.send(zmq::buffer(Encode(ping)));
  bool answered = false;
  std::string refusal;
  raw.set(zmq::sockopt::rcvtimeo, 20000);
  for (int i = 0; i < 10 && !answered; ++i) {
    zmq::message_t reply;
    if (!raw.recv(reply)) break;
    proto::Envelope envelope;
    if (!envelope.ParseFromString(reply.to_string())) continue;
    if (envelope.has_refusal()) refusal = envelope.refusal().reason();
    answered = envelope.has_pong() && envelope.pong().nonce() == 42;
  }
  EXPECT_TRUE(answered);
  EXPECT_NE(refusal.find("protocol version 99"), std::string::npos) << refusal;

  // So does `ponder probe`, and a real actor completes the run.
  Cluster probe_dir("bad_messages_probe");
  ChildProcess probe =
      ChildProcess::Spawn(
          {.argv = {PONDER_BINARY, "probe", "--connect=" + cluster.endpoint(),
                    "--timeout=10s"},
           .log_path = probe_dir.run_dir() + ".log",
           .name = "probe"})
          .value();
  EXPECT_EQ(probe.WaitFor(30).value_or(-1), 0);
  cluster.StartActor({});
  ASSERT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
  EXPECT_EQ(cluster.WaitActor(0), 0) << cluster.ActorLog(0);
  Json summary = cluster.ReadJson("summary.json");
  EXPECT_EQ(Number(summary, "bad_messages"), bad_count);
  EXPECT_GT(Number(summary, "episodes"), 0);
}

}  // namespace
}  // namespace ponder
