// A real learner flooded with hostile messages over TCP while a real actor
// plays: 10^6 seeded mutations of valid envelopes (bit flips, truncations,
// splices, hostile field values, other protocol versions, several frames;
// tests/testing/envelope_mutator.h) from three DEALERs and 220 short-lived
// ones, plus a peer past the socket's size limit and one that does not
// speak ZeroMQ. The learner must answer throughout, count exactly the
// messages it should drop, keep its peak memory bounded and still finish
// the run with a result.
//
// Deterministic: the messages come from fixed seeds, no hostile peer is
// ever admitted (their Hellos carry a wrong settings hash), and the run has
// a modeled budget, which only the actor's work advances. Should the flood
// fall behind the run, the actor is paused (SIGSTOP) until the flood has
// caught up, so the run never ends before every message was handled,
// however slowly a machine or a sanitizer build gets through them.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>
#include <zmq.hpp>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "experiment/child_process.h"
#include "google/protobuf/stubs/logging.h"
#include "gtest/gtest.h"
#include "proto/ponder.pb.h"
#include "rundir/run_reader.h"
#include "settings/experiment_settings.h"
#include "tests/e2e/cluster.h"
#include "tests/testing/envelope_mutator.h"
#include "tests/testing/sanitizers.h"
#include "tests/testing/valid_envelopes.h"
#include "transport/convert.h"
#include "transport/validation.h"
#include "transport/wire_shape.h"

namespace ponder {
namespace {

constexpr int kFloodPeers = 3;
constexpr int kChunk = 1000;  // messages per peer between pings
// 330 x 3 x 1000 = 990,000 messages. Under ASan the learner handles them
// about ten times slower, so the sanitizer tree sends a fifth of them.
constexpr int kRounds = kAsan ? 66 : 330;
constexpr int kChurns = 11;         // times during the flood
constexpr int kChurnPeers = 20;     // each time, 20 peers
constexpr int kChurnMessages = 50;  // of 50 messages each
constexpr int kTotal =
    kRounds * kFloodPeers * kChunk + kChurns * kChurnPeers * kChurnMessages;
static_assert(kAsan || kTotal == 1001000);
// The actor is paused while the budget's used share exceeds this share of
// the flood's progress: the run keeps a quarter of its budget for after.
constexpr double kPauseRatio = 0.75;

// The learner's peak resident memory after the flood. Its own needs are
// tens of megabytes; a leak per message (10^6 of them) would pass any
// bound here. Under ASan add its quarantine of freed memory (256 MiB) and
// shadow memory.
constexpr int64_t kMaxLearnerRssKiB = (kAsan ? 768 : 256) * 1024;

// The settings both processes get; the flood's seeds are made for them.
const std::vector<std::string>& RunFlags() {
  static const auto* flags =
      new std::vector<std::string>{"--env=cartpole", "--n_mcts=4", "--seed=3",
                                   "--budget_kind=modeled", "--budget=1000s"};
  return *flags;
}

// Whether the learner must count the message as bad: it has several
// frames, does not decode, or is neither a Hello nor a Ping (which a peer
// that has not said Hello may send).
bool CountedBad(const std::vector<std::string>& frames, const WireShape& shape,
                uint64_t learner_hash) {
  if (frames.size() != 1) return true;
  absl::StatusOr<proto::Envelope> envelope =
      DecodeEnvelope(frames[0], shape, Receiver::kLearner);
  if (!envelope.ok()) return true;
  if (envelope->has_hello()) {
    EXPECT_NE(envelope->hello().settings_hash(), learner_hash)
        << "a hostile Hello would be admitted";
  }
  return !envelope->has_hello() && !envelope->has_ping();
}

// A DEALER of the flood, with the pongs it waits for.
class Peer {
 public:
  Peer(zmq::context_t& context, const std::string& endpoint,
       const std::string& identity)
      : socket_(context, zmq::socket_type::dealer) {
    if (!identity.empty()) socket_.set(zmq::sockopt::routing_id, identity);
    socket_.set(zmq::sockopt::linger, 0);
    // Liveness, not timing: a learner that takes no message and answers no
    // ping for two minutes has stopped.
    socket_.set(zmq::sockopt::rcvtimeo, 120000);
    socket_.set(zmq::sockopt::sndtimeo, 120000);
    socket_.connect(endpoint);
  }

  // False if the learner took nothing for two minutes.
  bool Send(const std::vector<std::string>& frames) {
    for (size_t i = 0; i < frames.size(); ++i) {
      if (!socket_.send(zmq::buffer(frames[i]), i + 1 < frames.size()
                                                    ? zmq::send_flags::sndmore
                                                    : zmq::send_flags::none)) {
        return false;
      }
    }
    return true;
  }
  bool SendPing(uint64_t nonce) {
    return Send({MakeEnvelope([&](proto::Envelope* e) {
                   e->mutable_ping()->set_nonce(nonce);
                 }).SerializeAsString()});
  }
  // The Pong to `nonce`, skipping the refusals and pongs the flood earned;
  // nullopt if the learner fell silent.
  std::optional<proto::Pong> AwaitPong(uint64_t nonce) {
    while (true) {
      zmq::message_t reply;
      if (!socket_.recv(reply)) return std::nullopt;
      proto::Envelope envelope;
      if (envelope.ParseFromArray(reply.data(), reply.size()) &&
          envelope.has_pong() && envelope.pong().nonce() == nonce) {
        return envelope.pong();
      }
    }
  }

 private:
  zmq::socket_t socket_;
};

// The flood's own nonces, far from any a mutation produces.
uint64_t Nonce(uint64_t n) { return (uint64_t{0x5eed} << 48) + n; }

int Port(const std::string& endpoint) {
  absl::string_view port = endpoint;
  int number = 0;
  EXPECT_TRUE(absl::ConsumePrefix(&port, "tcp://127.0.0.1:") &&
              absl::SimpleAtoi(port, &number))
      << endpoint;
  return number;
}

constexpr size_t kGarbageBytes = 4096;

// Bytes that are not a ZeroMQ greeting, over plain TCP. ZeroMQ takes a
// stream that does not open with a greeting for its first protocol version
// (ZMTP/1.0: frames of a length byte, a flags byte and the body), so some of
// it may reach the learner as messages, at most one per two bytes.
void SendRawGarbage(int port, uint64_t seed) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) ==
      0) {
    std::string garbage(kGarbageBytes, '\0');
    for (size_t i = 0; i < garbage.size(); ++i) {
      garbage[i] = static_cast<char>((seed + i) * 0x9e3779b97f4a7c15ull >> 56);
    }
    // The learner may hang up first.
    (void)!write(fd, garbage.data(), garbage.size());
  }
  close(fd);
}

TEST(WireFloodTest, LearnerSurvivesAMillionHostileMessagesAndFinishes) {
  // The test decodes every message too; protobuf's complaints about
  // strings that are not UTF-8 would fill its output.
  google::protobuf::LogSilencer quiet;
  ExperimentConfig config;
  ASSERT_TRUE(ApplyFlagArgs(RunFlags(), &config).ok());
  absl::StatusOr<WireShape> shape = WireShape::For(config);
  ASSERT_TRUE(shape.ok()) << shape.status();
  absl::StatusOr<ValidEnvelopes> valid = MakeValidEnvelopes(config);
  ASSERT_TRUE(valid.ok()) << valid.status();
  std::vector<proto::Envelope> seeds = valid->to_learner;
  // Never admitted: an admitted peer is an actor, whose counts the modeled
  // budget trusts. Every bit differs, so no few bit flips restore the hash.
  seeds.front().mutable_hello()->set_settings_hash(~config.SettingsHash());
  seeds.insert(seeds.end(), valid->to_actor.begin(), valid->to_actor.end());
  // Frames below the socket's limit, or ZeroMQ would drop the peer's
  // connection and the messages queued on it.
  EnvelopeMutator mutator(
      seeds, {.seed = 1, .max_bytes = shape->max_message_bytes + 1024});

  Cluster cluster("wire_flood");
  std::vector<std::string> learner_flags = RunFlags();
  learner_flags.push_back("--actors=1");
  cluster.StartLearner(learner_flags);
  ASSERT_FALSE(cluster.endpoint().empty());
  std::vector<std::string> actor_flags = RunFlags();
  // It may be paused for a while, and the learner is busy.
  actor_flags.push_back("--learner_timeout=600s");
  const int actor = cluster.StartActor(actor_flags);

  zmq::context_t context;
  std::vector<std::unique_ptr<Peer>> flood;
  for (int i = 0; i < kFloodPeers; ++i) {
    flood.push_back(std::make_unique<Peer>(context, cluster.endpoint(),
                                           absl::StrCat("flood-", i)));
  }
  // Past ZMQ_MAXMSGSIZE: ZeroMQ drops this peer before the learner sees
  // anything. (Open until the end, so that the message surely leaves.)
  Peer oversized(context, cluster.endpoint(), "oversized");
  ASSERT_TRUE(oversized.Send({std::string(shape->socket_max_bytes + 1, 'x')}));
  int64_t garbage_bytes = 0;
  auto send_garbage = [&](uint64_t seed) {
    SendRawGarbage(Port(cluster.endpoint()), seed);
    garbage_bytes += kGarbageBytes;
  };
  send_garbage(0);

  int64_t sent = 0;
  int64_t expected_bad = 0;
  uint64_t nonces = 0;
  int pauses = 0;
  bool paused = false;
  auto send = [&](Peer& peer) {
    const std::vector<std::string> frames = mutator.Next();
    expected_bad += CountedBad(frames, *shape, config.SettingsHash()) ? 1 : 0;
    ++sent;
    return peer.Send(frames);
  };
  // Its lines but the million about dropped messages.
  auto learner_log = [&] {
    std::string lines;
    for (absl::string_view line :
         absl::StrSplit(cluster.ReadText("../logs/learner.log"), '\n')) {
      if (!absl::StrContains(line, "dropped a bad message") &&
          !absl::StrContains(line, "libprotobuf")) {
        absl::StrAppend(&lines, line, "\n");
      }
    }
    return lines;
  };
  for (int round = 0; round < kRounds; ++round) {
    for (auto& peer : flood) {
      for (int i = 0; i < kChunk; ++i) {
        ASSERT_TRUE(send(*peer)) << "stuck after " << sent << "\n"
                                 << learner_log();
      }
    }
    std::optional<proto::Pong> pong;
    for (auto& peer : flood) {
      const uint64_t nonce = Nonce(++nonces);
      ASSERT_TRUE(peer->SendPing(nonce));
      pong = peer->AwaitPong(nonce);
      ASSERT_TRUE(pong.has_value())
          << "the learner stopped answering after " << sent << " messages\n"
          << learner_log();
    }
    // A stranger learns only that the learner is alive; the run's state
    // comes from its progress.json.
    EXPECT_EQ(pong->state(), proto::RUN_STATE_UNSPECIFIED);
    absl::StatusOr<RunProgress> progress = ReadRunProgress(cluster.run_dir());
    ASSERT_TRUE(progress.ok()) << progress.status();
    ASSERT_TRUE(progress->state == proto::RUN_STATE_WAITING_FOR_ACTORS ||
                progress->state == proto::RUN_STATE_RUNNING)
        << "the run ended before the flood: state " << progress->state << "\n"
        << learner_log();
    const bool behind =
        progress->time_s >
        kPauseRatio * progress->budget_s * sent / static_cast<double>(kTotal);
    if (behind != paused) {
      cluster.actor(actor).Signal(behind ? SIGSTOP : SIGCONT);
      paused = behind;
      pauses += behind ? 1 : 0;
    }
    if ((round + 1) % (kRounds / kChurns) == 0) {
      for (int i = 0; i < kChurnPeers; ++i) {
        // ZeroMQ's own identities, a new one each time.
        Peer churn(context, cluster.endpoint(), "");
        for (int j = 0; j < kChurnMessages; ++j) ASSERT_TRUE(send(churn));
        const uint64_t nonce = Nonce(++nonces);
        ASSERT_TRUE(churn.SendPing(nonce));
        ASSERT_TRUE(churn.AwaitPong(nonce).has_value()) << learner_log();
      }
      send_garbage(round);
    }
  }
  ASSERT_EQ(sent, kTotal);
  const int64_t peak_rss_kib = cluster.LearnerPeakRssKiB();
  if (paused) cluster.actor(actor).Signal(SIGCONT);

  ASSERT_EQ(cluster.WaitLearner(600), 0) << learner_log();
  EXPECT_EQ(cluster.WaitActor(actor, 60), 0)
      << TailOfFile(cluster.actor(actor).log_path(), 20);
  Json summary = cluster.ReadJson("summary.json");
  EXPECT_TRUE(JsonGet<bool>(summary, "finished").value_or(false));
  EXPECT_TRUE(JsonGet<double>(summary, "final_performance").ok())
      << DumpJson(summary);
  const int64_t bad = JsonGet<int64_t>(summary, "bad_messages").value_or(-1);
  // Exactly the ZeroMQ peers' bad messages, and whatever of the raw bytes
  // ZeroMQ passed on as messages; nothing from the real actor, which
  // counts what it drops too.
  EXPECT_GE(bad, expected_bad);
  EXPECT_LE(bad, expected_bad + garbage_bytes / 2);
  const std::string actor_log =
      ReadFile(cluster.actor(actor).log_path()).value_or("");
  EXPECT_FALSE(absl::StrContains(actor_log, "dropped a bad message"))
      << actor_log;
  EXPECT_GT(peak_rss_kib, 0);
  EXPECT_LT(peak_rss_kib, kMaxLearnerRssKiB);
  std::printf(
      "%lld messages sent, %lld counted bad (expected %lld); learner peak "
      "RSS %lld MiB (bound %lld); actor paused %d times; %lld episodes\n",
      static_cast<long long>(sent), static_cast<long long>(bad),
      static_cast<long long>(expected_bad),
      static_cast<long long>(peak_rss_kib / 1024),
      static_cast<long long>(kMaxLearnerRssKiB / 1024), pauses,
      static_cast<long long>(
          JsonGet<int64_t>(summary, "episodes").value_or(-1)));
}

}  // namespace
}  // namespace ponder
