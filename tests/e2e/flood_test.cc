// Floods that grew a real learner's log without bound or killed it (issue
// 28), each repeated against a learner over loopback TCP, with what it
// leaves measured: protobuf's own lines for strings that are not UTF-8,
// Hellos of an old protocol, an admitted actor that never reads, and 1,100
// idle TCP connections under a 1,024 open-file limit.
//
// The learners have no keys (`ponder learner` on loopback), so the floods
// come from strangers; `ponder run` would refuse them at the handshake.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>
#include <zmq.hpp>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "common/clock.h"
#include "common/file_limit.h"
#include "gtest/gtest.h"
#include "proto/ponder.pb.h"
#include "rundir/run_reader.h"
#include "settings/experiment_config.h"
#include "tests/e2e/cluster.h"
#include "transport/convert.h"
#include "transport/validation.h"

namespace ponder {
namespace {

// How long each flood lasts: long enough for a rate limit's second line.
constexpr double kFloodS = 2.0;
// A flooded learner's log: its ordinary lines and a few per kind of flood.
constexpr int kMaxLogLines = 40;

int Lines(const std::string& log) {
  return static_cast<int>(std::vector<absl::string_view>(
                              absl::StrSplit(log, '\n', absl::SkipEmpty()))
                              .size());
}

// A raw DEALER that sends as fast as the learner takes (and never reads,
// unless told to).
class Flooder {
 public:
  Flooder(zmq::context_t& context, const std::string& endpoint)
      : socket_(context, zmq::socket_type::dealer) {
    socket_.set(zmq::sockopt::routing_id, "flooder");
    socket_.set(zmq::sockopt::linger, 0);
    socket_.set(zmq::sockopt::sndtimeo, 2000);
    // The learner's answers stay unread: its queue to this peer fills.
    socket_.set(zmq::sockopt::rcvhwm, 1);
    socket_.connect(endpoint);
  }
  // Sends `bytes` for kFloodS; returns how many were sent.
  int64_t Flood(const std::string& bytes) {
    int64_t sent = 0;
    const double end = MonotonicSeconds() + kFloodS;
    while (MonotonicSeconds() < end) {
      if (socket_.send(zmq::buffer(bytes), zmq::send_flags::none)) ++sent;
    }
    return sent;
  }
  void Send(const std::string& bytes) {
    EXPECT_TRUE(socket_.send(zmq::buffer(bytes), zmq::send_flags::none));
  }

 private:
  zmq::socket_t socket_;
};

// A learner waiting for an actor that never comes: it takes whatever
// arrives, and stops on SIGTERM with its report.
void StartWaitingLearner(Cluster& cluster) {
  cluster.StartLearner({"--actors=1", "--budget=60s", "--n_mcts=4"});
  ASSERT_FALSE(cluster.endpoint().empty()) << cluster.LearnerLog();
}

// The learner's log once it stopped, and its summary's bad message count.
std::string StopAndLog(Cluster& cluster, int64_t* bad_messages) {
  // Past the rate limits' interval, so a left-out count is logged.
  cluster.learner().Signal(SIGTERM);
  EXPECT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
  *bad_messages =
      JsonGet<int64_t>(cluster.ReadJson("summary.json"), "bad_messages")
          .value_or(-1);
  return cluster.LearnerLog();
}

// The issue: protobuf logged two error lines for each 8-byte message whose
// string is not UTF-8 (20.9 MB of log in 10 s).
TEST(FloodTest, StringsThatAreNotUtf8AreLoggedRateLimited) {
  Cluster cluster("not_utf8");
  StartWaitingLearner(cluster);
  zmq::context_t context;
  Flooder flooder(context, cluster.endpoint());
  // Envelope{protocol_version: 1, hello: {actor_name: "\xff\xfe"}}.
  const std::string bad = std::string("\x08\x01\x12\x04\x0a\x02\xff\xfe", 8);
  const int64_t sent = flooder.Flood(bad);
  int64_t bad_messages = 0;
  const std::string log = StopAndLog(cluster, &bad_messages);
  std::printf("%lld messages of 8 bytes: log %zu bytes, %d lines\n",
              static_cast<long long>(sent), log.size(), Lines(log));
  // The learner had not taken every queued message when it was stopped.
  EXPECT_GT(bad_messages, 1000);
  EXPECT_NE(log.find("protobuf: "), std::string::npos) << log;
  EXPECT_LT(Lines(log), kMaxLogLines) << log;
}

// The issue: "refused a peer" for every Hello of an old protocol (17,421
// lines in 10 s).
TEST(FloodTest, OldProtocolHellosAreLoggedRateLimited) {
  Cluster cluster("old_protocol");
  StartWaitingLearner(cluster);
  zmq::context_t context;
  Flooder flooder(context, cluster.endpoint());
  proto::Envelope hello;
  hello.set_protocol_version(static_cast<proto::ProtocolVersion>(2));
  hello.mutable_hello()->set_actor_name("old");
  const int64_t sent = flooder.Flood(hello.SerializeAsString());
  int64_t bad_messages = 0;
  const std::string log = StopAndLog(cluster, &bad_messages);
  std::printf("%lld old-protocol Hellos: log %zu bytes, %d lines\n",
              static_cast<long long>(sent), log.size(), Lines(log));
  // The learner had not taken every queued message when it was stopped.
  EXPECT_GT(bad_messages, 1000);
  EXPECT_NE(log.find("refused a peer: protocol version 2"), std::string::npos)
      << log;
  EXPECT_LT(Lines(log), kMaxLogLines) << log;
}

// The issue: "send queue full" for every message to an admitted actor that
// never reads (27,833 lines in 15 s). Its name, with a newline and a
// terminal escape in it, could also forge a line of the log.
TEST(FloodTest, AnActorThatNeverReadsIsLoggedRateLimited) {
  static constexpr char kDeafName[] =
      "deaf\n2026-12-13T14:55:01.123Z learner: forged\x1b[2J";
  Cluster cluster("never_reads");
  StartWaitingLearner(cluster);
  absl::StatusOr<ExperimentConfig> config = ReadRunConfig(cluster.run_dir());
  ASSERT_TRUE(config.ok()) << config.status();
  int64_t sent = 0;
  {
    zmq::context_t context;
    Flooder flooder(context, cluster.endpoint());
    const proto::Envelope hello = MakeEnvelope([&](proto::Envelope* e) {
      e->mutable_hello()->set_actor_name(kDeafName);
      e->mutable_hello()->set_settings_hash(config->SettingsHash());
      ToProto(config->AgreedSettings(), e->mutable_hello()->mutable_settings());
    });
    flooder.Send(hello.SerializeAsString());
    // Each Ping wants a Pong, which finds the queue full.
    const proto::Envelope ping = MakeEnvelope(
        [](proto::Envelope* e) { e->mutable_ping()->set_nonce(1); });
    sent = flooder.Flood(ping.SerializeAsString());
  }
  // Its connection is gone: the learner need not wait for its report.
  int64_t bad_messages = 0;
  const std::string log = StopAndLog(cluster, &bad_messages);
  std::printf("%lld Pings unread: log %zu bytes, %d lines\n",
              static_cast<long long>(sent), log.size(), Lines(log));
  EXPECT_GT(sent, 1000);
  EXPECT_EQ(bad_messages, 0);
  EXPECT_NE(log.find("could not send to actor-0: send queue full"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("welcomed deaf\\x0a2026-12-13T14:55:01.123Z learner: "
                     "forged\\x1b[2J as actor-0"),
            std::string::npos)
      << log;
  EXPECT_EQ(log.find("\n2026-12-13T14:55:01.123Z"), std::string::npos) << log;
  EXPECT_EQ(log.find('\x1b'), std::string::npos) << log;
  EXPECT_LT(Lines(log), kMaxLogLines) << log;
}

// An idle TCP connection to `port` on loopback: no greeting, no Hello.
int IdleConnection(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return -1;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) !=
      0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// The issue: 1,100 idle TCP connections under the common 1,024 open-file
// limit killed the learner ("cannot create progress.json.tmp: Too many open
// files", exit 1, no summary).
TEST(FloodTest, IdleConnectionsLeaveTheLearnerItsFiles) {
  constexpr int kConnections = 1100;
  if (RaiseOpenFileLimit() < kConnections + 64) {
    GTEST_SKIP() << "this process may not open " << kConnections
                 << " connections (open-file limit " << OpenFileLimit() << ")";
  }
  Cluster cluster("idle_connections");
  cluster.LimitLearnerOpenFiles(1024);
  StartWaitingLearner(cluster);
  int port = 0;
  ASSERT_TRUE(absl::SimpleAtoi(
      cluster.endpoint().substr(cluster.endpoint().rfind(':') + 1), &port));
  std::vector<int> connections;
  for (int i = 0; i < kConnections; ++i) {
    const int fd = IdleConnection(port);
    if (fd >= 0) connections.push_back(fd);
  }
  // progress.json is rewritten every half second: the learner can still
  // create its files while the connections are held.
  absl::StatusOr<RunProgress> before = ReadRunProgress(cluster.run_dir());
  absl::SleepFor(absl::Seconds(1.5));
  absl::StatusOr<RunProgress> after = ReadRunProgress(cluster.run_dir());
  ASSERT_TRUE(before.ok() && after.ok()) << cluster.LearnerLog();
  EXPECT_GT(after->heartbeat_unix_s, before->heartbeat_unix_s);
  int64_t bad_messages = 0;
  const std::string log = StopAndLog(cluster, &bad_messages);
  for (int fd : connections) ::close(fd);
  std::printf("%zu idle connections: log %d lines\n", connections.size(),
              Lines(log));
  EXPECT_EQ(connections.size(), kConnections);
  EXPECT_NE(log.find("cut a connection"), std::string::npos) << log;
  EXPECT_LT(Lines(log), kMaxLogLines) << log;
}

}  // namespace
}  // namespace ponder
