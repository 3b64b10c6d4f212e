// CURVE over real loopback TCP: a peer with the right keys talks to the
// learner; one without keys, with an unauthorized key or with the wrong
// learner key gets nothing through, and the learner counts the refusal.
#include <memory>
#include <optional>
#include <string>

#include "common/clock.h"
#include "gtest/gtest.h"
#include "transport/convert.h"
#include "transport/socket.h"

namespace ponder {
namespace {

constexpr size_t kMaxBytes = 1 << 20;
// Far above what a handshake takes; only a broken test waits this long.
constexpr double kPatienceS = 60.0;

proto::Envelope Ping(uint64_t nonce) {
  return MakeEnvelope(
      [&](proto::Envelope* e) { e->mutable_ping()->set_nonce(nonce); });
}

class SocketSecurityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    learner_keys_ = *GenerateCurveKeyPair();
    actor_keys_ = *GenerateCurveKeyPair();
    SocketSecurity server;
    server.curve = true;
    server.own = learner_keys_;
    server.authorized_keys = {actor_keys_.public_key};
    absl::StatusOr<std::unique_ptr<Socket>> learner =
        Socket::Bind("tcp://127.0.0.1:*", kMaxBytes, server);
    ASSERT_TRUE(learner.ok()) << learner.status();
    learner_ = *std::move(learner);
  }

  SocketSecurity Client(const CurveKeyPair& own, const std::string& learner) {
    SocketSecurity client;
    client.curve = true;
    client.own = own;
    client.learner_public_key = learner;
    return client;
  }

  std::unique_ptr<Socket> Peer(const SocketSecurity& security) {
    absl::StatusOr<std::unique_ptr<Socket>> peer =
        Socket::Connect(learner_->endpoint(), "peer", kMaxBytes, security);
    EXPECT_TRUE(peer.ok()) << peer.status();
    return peer.ok() ? *std::move(peer) : nullptr;
  }

  // The learner's first message, if one comes before it refuses a
  // connection (or kPatienceS passes).
  std::optional<RawMessage> FirstMessageOrRefusal() {
    const double give_up = MonotonicSeconds() + kPatienceS;
    while (MonotonicSeconds() < give_up &&
           learner_->refused_connections() == 0) {
      absl::StatusOr<std::optional<RawMessage>> message =
          learner_->Receive(0.05);
      EXPECT_TRUE(message.ok()) << message.status();
      if (message.ok() && message->has_value()) return **message;
    }
    return std::nullopt;
  }

  void ExpectRefused(const SocketSecurity& security) {
    std::unique_ptr<Socket> peer = Peer(security);
    ASSERT_NE(peer, nullptr);
    ASSERT_TRUE(peer->Send(Ping(1)).ok());
    EXPECT_FALSE(FirstMessageOrRefusal().has_value());
    EXPECT_GE(learner_->refused_connections(), 1);
    // Nothing arrives after the refusal either.
    absl::StatusOr<std::optional<RawMessage>> late = learner_->Receive(0.2);
    ASSERT_TRUE(late.ok());
    EXPECT_FALSE(late->has_value());
  }

  CurveKeyPair learner_keys_;
  CurveKeyPair actor_keys_;
  std::unique_ptr<Socket> learner_;
};

TEST_F(SocketSecurityTest, TheRightKeysTalkBothWays) {
  std::unique_ptr<Socket> peer =
      Peer(Client(actor_keys_, learner_keys_.public_key));
  ASSERT_NE(peer, nullptr);
  ASSERT_TRUE(peer->Send(Ping(42)).ok());
  std::optional<RawMessage> message = FirstMessageOrRefusal();
  ASSERT_TRUE(message.has_value());
  EXPECT_EQ(message->peer, "peer");
  ASSERT_TRUE(learner_->SendTo(message->peer, Ping(43)).ok());
  absl::StatusOr<std::optional<RawMessage>> reply = peer->Receive(kPatienceS);
  ASSERT_TRUE(reply.ok() && reply->has_value());
  proto::Envelope envelope;
  ASSERT_TRUE(envelope.ParseFromString((*reply)->payload));
  EXPECT_EQ(envelope.ping().nonce(), 43u);
  EXPECT_EQ(learner_->refused_connections(), 0);
}

TEST_F(SocketSecurityTest, APeerWithoutKeysIsRefused) {
  ExpectRefused(SocketSecurity{});
}

TEST_F(SocketSecurityTest, AnUnauthorizedClientKeyIsRefused) {
  ExpectRefused(Client(*GenerateCurveKeyPair(), learner_keys_.public_key));
}

TEST_F(SocketSecurityTest, AWrongLearnerKeyIsRefused) {
  ExpectRefused(Client(actor_keys_, GenerateCurveKeyPair()->public_key));
}

TEST_F(SocketSecurityTest, BadKeysAreErrorsNotSockets) {
  SocketSecurity bad = Client(actor_keys_, "not a key");
  absl::StatusOr<std::unique_ptr<Socket>> peer =
      Socket::Connect(learner_->endpoint(), "peer", kMaxBytes, bad);
  ASSERT_FALSE(peer.ok());
  EXPECT_NE(peer.status().message().find("learner's public key"),
            std::string::npos)
      << peer.status();
  // One CURVE learner per process: its ZAP handler is process-wide.
  SocketSecurity server;
  server.curve = true;
  server.own = learner_keys_;
  server.authorized_keys = {actor_keys_.public_key};
  EXPECT_FALSE(Socket::Bind("tcp://127.0.0.1:*", kMaxBytes, server).ok());
  server.authorized_keys.clear();
  learner_.reset();
  EXPECT_FALSE(Socket::Bind("tcp://127.0.0.1:*", kMaxBytes, server).ok());
}

TEST(IsLocalEndpointTest, OnlyLoopbackAndHostLocalTransports) {
  for (const char* local :
       {"tcp://127.0.0.1:5555", "tcp://127.3.2.1:*", "tcp://[::1]:5555",
        "tcp://::1:5555", "ipc:///tmp/learner.ipc", "inproc://learner"}) {
    EXPECT_TRUE(IsLocalEndpoint(local)) << local;
  }
  for (const char* remote :
       {"tcp://*:5555", "tcp://0.0.0.0:5555", "tcp://10.0.0.1:5555",
        "tcp://[::]:5555", "tcp://eth0:5555", "tcp://localhost:5555",
        "tcp://learner:5555", "tcp://128.0.0.1:5555", "tcp://127.0.0.1",
        "udp://127.0.0.1:5555", "pgm://eth0;239.192.1.1:5555"}) {
    EXPECT_FALSE(IsLocalEndpoint(remote)) << remote;
  }
}

}  // namespace
}  // namespace ponder
