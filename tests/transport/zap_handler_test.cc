// The ZAP handler answers RFC 27 requests: an authorized CURVE key is
// admitted (its key becomes the user id), anything else is refused and
// counted; only one handler fits a context.
#include "transport/zap_handler.h"

#include <zmq.h>

#include <iterator>
#include <string>
#include <vector>
#include <zmq_addon.hpp>

#include "gtest/gtest.h"
#include "transport/curve_keys.h"

namespace ponder {
namespace {

class ZapHandlerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    allowed_ = *GenerateCurveKeyPair();
    stranger_ = *GenerateCurveKeyPair();
    absl::StatusOr<std::unique_ptr<ZapHandler>> zap =
        ZapHandler::Start(context_, Options());
    ASSERT_TRUE(zap.ok()) << zap.status();
    zap_ = *std::move(zap);
    client_.set(zmq::sockopt::linger, 0);
    client_.connect("inproc://zeromq.zap.01");
  }

  virtual ZapHandlerOptions Options() {
    return {.authorized_keys = {allowed_.public_key}};
  }

  // Sends `frames` and returns the reply's frames.
  std::vector<std::string> Ask(const std::vector<std::string>& frames) {
    std::vector<zmq::const_buffer> buffers;
    for (const std::string& frame : frames) {
      buffers.push_back(zmq::buffer(frame));
    }
    zmq::send_multipart(client_, buffers);
    std::vector<zmq::message_t> reply;
    EXPECT_TRUE(zmq::recv_multipart(client_, std::back_inserter(reply)));
    std::vector<std::string> texts;
    for (const zmq::message_t& frame : reply)
      texts.push_back(frame.to_string());
    EXPECT_EQ(texts.size(), 6u);
    texts.resize(6);
    return texts;
  }

  // RFC 27: version, request id, domain, address, identity, mechanism,
  // then the client's binary public key.
  std::vector<std::string> AskCurve(const std::string& z85_key) {
    std::string key(32, '\0');
    EXPECT_NE(
        zmq_z85_decode(reinterpret_cast<uint8_t*>(key.data()), z85_key.c_str()),
        nullptr);
    return Ask({"1.0", "7", "", "10.0.0.9", "", "CURVE", key});
  }

  zmq::context_t context_;
  CurveKeyPair allowed_;
  CurveKeyPair stranger_;
  std::unique_ptr<ZapHandler> zap_;
  zmq::socket_t client_{context_, zmq::socket_type::req};
};

TEST_F(ZapHandlerTest, AdmitsAnAuthorizedKey) {
  const std::vector<std::string> reply = AskCurve(allowed_.public_key);
  ASSERT_EQ(reply.size(), 6u);
  EXPECT_EQ(reply[0], "1.0");
  EXPECT_EQ(reply[1], "7");  // the request id comes back
  EXPECT_EQ(reply[2], "200");
  EXPECT_EQ(reply[4], allowed_.public_key);  // the user id
  EXPECT_EQ(zap_->accepted(), 1);
  EXPECT_EQ(zap_->denied(), 0);
}

TEST_F(ZapHandlerTest, RefusesAnUnknownKey) {
  const std::vector<std::string> reply = AskCurve(stranger_.public_key);
  ASSERT_EQ(reply.size(), 6u);
  EXPECT_EQ(reply[2], "400");
  EXPECT_NE(reply[3].find("not in --authorized_keys"), std::string::npos)
      << reply[3];
  EXPECT_EQ(reply[4], "");
  EXPECT_EQ(zap_->accepted(), 0);
  EXPECT_EQ(zap_->denied(), 1);
}

TEST_F(ZapHandlerTest, RefusesOtherMechanismsAndMalformedRequests) {
  struct Case {
    std::vector<std::string> request;
    std::string status;
  };
  const std::vector<Case> cases = {
      {{"1.0", "1", "", "10.0.0.9", "", "NULL"}, "400"},
      {{"9.9", "2", "", "", "", "CURVE", std::string(32, 'k')}, "500"},
      {{"1.0"}, "500"},
      // A CURVE key that is not 32 bytes.
      {{"1.0", "3", "", "", "", "CURVE", "short"}, "400"},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(Ask(c.request)[2], c.status) << c.request[0];
  }
  EXPECT_EQ(zap_->denied(), 4);
  EXPECT_EQ(zap_->accepted(), 0);
}

TEST_F(ZapHandlerTest, OneHandlerPerContext) {
  absl::StatusOr<std::unique_ptr<ZapHandler>> second =
      ZapHandler::Start(context_, Options());
  ASSERT_FALSE(second.ok());
  EXPECT_NE(second.status().message().find("another one is running"),
            std::string::npos)
      << second.status();
}

TEST_F(ZapHandlerTest, StopsSoItsContextCanEnd) {
  zap_.reset();
  client_.close();
  // With a socket left open this would block forever.
  context_.close();
  SUCCEED();
}

// The keys are reread before every request (reload_every 0): what the
// directory holds now decides.
class ZapHandlerReloadTest : public ZapHandlerTest {
 protected:
  ZapHandlerOptions Options() override {
    return {.authorized_keys = {allowed_.public_key},
            .reload = [this] { return keys_now_; },
            .reload_every = std::chrono::milliseconds(0)};
  }
  // Written by the test, read on the handler's thread between requests
  // (each Ask waits for its reply).
  absl::StatusOr<std::vector<std::string>> keys_now_;
};

TEST_F(ZapHandlerReloadTest, AnAddedKeyIsAdmittedAndARemovedOneRefused) {
  keys_now_ = std::vector<std::string>{allowed_.public_key};
  EXPECT_EQ(AskCurve(stranger_.public_key)[2], "400");
  keys_now_ = std::vector<std::string>{stranger_.public_key};
  EXPECT_EQ(AskCurve(stranger_.public_key)[2], "200");
  EXPECT_EQ(AskCurve(allowed_.public_key)[2], "400");
  EXPECT_EQ(zap_->accepted(), 1);
  EXPECT_EQ(zap_->denied(), 2);
}

TEST_F(ZapHandlerReloadTest, AFailedRereadKeepsTheKeysReadBefore) {
  keys_now_ = std::vector<std::string>{stranger_.public_key};
  EXPECT_EQ(AskCurve(stranger_.public_key)[2], "200");
  keys_now_ = absl::FailedPreconditionError("a half-copied key file");
  EXPECT_EQ(AskCurve(stranger_.public_key)[2], "200");
  EXPECT_EQ(AskCurve(allowed_.public_key)[2], "400");
}

}  // namespace
}  // namespace ponder
