// Sockets over real TCP loopback: dropped connections are reported, and
// the run id is stamped on what is sent.
#include "transport/socket.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "transport/convert.h"

namespace ponder {
namespace {

constexpr size_t kMaxBytes = 1 << 20;

proto::Envelope Ping() {
  return MakeEnvelope(
      [](proto::Envelope* e) { e->mutable_ping()->set_nonce(1); });
}

std::optional<RawMessage> ReceiveOne(Socket* socket) {
  for (int i = 0; i < 500; ++i) {
    absl::StatusOr<std::optional<RawMessage>> raw = socket->Receive(0.01);
    EXPECT_TRUE(raw.ok()) << raw.status();
    if (raw.ok() && raw->has_value()) return **raw;
  }
  return std::nullopt;
}

TEST(SocketTest, TheRouterNamesPeersWhoseConnectionDropped) {
  absl::StatusOr<std::unique_ptr<Socket>> router =
      Socket::Bind("tcp://127.0.0.1:*", kMaxBytes);
  ASSERT_TRUE(router.ok()) << router.status();
  absl::StatusOr<std::unique_ptr<Socket>> stays =
      Socket::Connect((*router)->endpoint(), "stays", kMaxBytes);
  absl::StatusOr<std::unique_ptr<Socket>> goes =
      Socket::Connect((*router)->endpoint(), "goes", kMaxBytes);
  ASSERT_TRUE(stays.ok() && goes.ok());
  ASSERT_TRUE((*stays)->Send(Ping()).ok());
  ASSERT_TRUE((*goes)->Send(Ping()).ok());
  ASSERT_TRUE(ReceiveOne(router->get()).has_value());
  ASSERT_TRUE(ReceiveOne(router->get()).has_value());
  goes->reset();
  std::vector<std::string> dropped;
  for (int i = 0; i < 500 && dropped.empty(); ++i) {
    dropped = (*router)->TakeDisconnectedPeers();
    absl::StatusOr<std::optional<RawMessage>> raw = (*router)->Receive(0.01);
    ASSERT_TRUE(raw.ok());
  }
  EXPECT_EQ(dropped, std::vector<std::string>{"goes"});
  EXPECT_TRUE((*router)->TakeDisconnectedPeers().empty());
}

TEST(SocketTest, ADealerNoticesItsLearnerGoing) {
  absl::StatusOr<std::unique_ptr<Socket>> router =
      Socket::Bind("tcp://127.0.0.1:*", kMaxBytes);
  ASSERT_TRUE(router.ok());
  absl::StatusOr<std::unique_ptr<Socket>> dealer =
      Socket::Connect((*router)->endpoint(), "actor", kMaxBytes);
  ASSERT_TRUE(dealer.ok());
  ASSERT_TRUE((*dealer)->Send(Ping()).ok());
  ASSERT_TRUE(ReceiveOne(router->get()).has_value());
  EXPECT_FALSE((*dealer)->TakeDisconnected());
  router->reset();
  bool dropped = false;
  for (int i = 0; i < 500 && !dropped; ++i) {
    dropped = (*dealer)->TakeDisconnected();
    ASSERT_TRUE((*dealer)->Receive(0.01).ok());
  }
  EXPECT_TRUE(dropped);
}

TEST(SocketTest, EverythingSentCarriesTheStampedRunId) {
  absl::StatusOr<std::unique_ptr<Socket>> router =
      Socket::Bind("tcp://127.0.0.1:*", kMaxBytes);
  absl::StatusOr<std::unique_ptr<Socket>> dealer =
      Socket::Connect((*router)->endpoint(), "actor", kMaxBytes);
  ASSERT_TRUE(router.ok() && dealer.ok());
  proto::Envelope claims_other = Ping();
  claims_other.set_run_id(5);
  (*dealer)->StampRunId(0x1234567890abcdefULL);
  ASSERT_TRUE((*dealer)->Send(claims_other).ok());
  std::optional<RawMessage> raw = ReceiveOne(router->get());
  ASSERT_TRUE(raw.has_value());
  proto::Envelope received;
  ASSERT_TRUE(received.ParseFromString(raw->payload));
  EXPECT_EQ(received.run_id(), 0x1234567890abcdefULL);
  EXPECT_TRUE(received.has_ping());
}

TEST(CheckEndpointPortTest, RefusesAPortAbove65535) {
  EXPECT_TRUE(CheckEndpointPort("--bind", "tcp://127.0.0.1:5555").ok());
  EXPECT_TRUE(CheckEndpointPort("--bind", "tcp://127.0.0.1:*").ok());
  EXPECT_TRUE(CheckEndpointPort("--bind", "tcp://[::1]:65535").ok());
  EXPECT_TRUE(CheckEndpointPort("--bind", "ipc:///tmp/x:99999").ok());
  const absl::Status refused =
      CheckEndpointPort("--bind", "tcp://127.0.0.1:99999");
  EXPECT_EQ(refused.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(refused.message().find("--bind=tcp://127.0.0.1:99999: port 99999"),
            std::string::npos)
      << refused;
  EXPECT_FALSE(Socket::Bind("tcp://127.0.0.1:99999", 1024).ok());
  EXPECT_FALSE(Socket::Connect("tcp://127.0.0.1:65536", "a", 1024).ok());
}

}  // namespace
}  // namespace ponder
