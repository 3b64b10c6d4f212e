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

std::vector<uint8_t> Binary(const std::string& z85) {
  std::vector<uint8_t> bytes(32);
  EXPECT_NE(zmq_z85_decode(bytes.data(), z85.c_str()), nullptr);
  return bytes;
}

class ZapHandlerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    allowed_ = *GenerateCurveKeyPair();
    stranger_ = *GenerateCurveKeyPair();
    absl::StatusOr<std::unique_ptr<ZapHandler>> zap =
        ZapHandler::Start(context_, {allowed_.public_key}, nullptr);
    ASSERT_TRUE(zap.ok()) << zap.status();
    zap_ = *std::move(zap);
    client_.set(zmq::sockopt::linger, 0);
    client_.connect("inproc://zeromq.zap.01");
  }

  // Sends `frames` and returns the reply's frames.
  std::vector<std::string> Ask(const std::vector<zmq::const_buffer>& frames) {
    zmq::send_multipart(client_, frames);
    std::vector<zmq::message_t> reply;
    EXPECT_TRUE(zmq::recv_multipart(client_, std::back_inserter(reply)));
    std::vector<std::string> texts;
    for (const zmq::message_t& frame : reply)
      texts.push_back(frame.to_string());
    return texts;
  }

  std::vector<std::string> AskCurve(const std::string& z85_key) {
    const std::vector<uint8_t> key = Binary(z85_key);
    return Ask({zmq::str_buffer("1.0"), zmq::str_buffer("7"),
                zmq::str_buffer(""), zmq::str_buffer("10.0.0.9"),
                zmq::str_buffer(""), zmq::str_buffer("CURVE"),
                zmq::buffer(key)});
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
  std::vector<std::string> reply =
      Ask({zmq::str_buffer("1.0"), zmq::str_buffer("1"), zmq::str_buffer(""),
           zmq::str_buffer("10.0.0.9"), zmq::str_buffer(""),
           zmq::str_buffer("NULL")});
  ASSERT_EQ(reply.size(), 6u);
  EXPECT_EQ(reply[2], "400");
  reply = Ask({zmq::str_buffer("9.9"), zmq::str_buffer("2"),
               zmq::str_buffer(""), zmq::str_buffer(""), zmq::str_buffer(""),
               zmq::str_buffer("CURVE"), zmq::str_buffer("short")});
  ASSERT_EQ(reply.size(), 6u);
  EXPECT_EQ(reply[2], "500");
  reply = Ask({zmq::str_buffer("1.0")});
  ASSERT_EQ(reply.size(), 6u);
  EXPECT_EQ(reply[2], "500");
  // A CURVE request whose key is not 32 bytes.
  reply = Ask({zmq::str_buffer("1.0"), zmq::str_buffer("3"),
               zmq::str_buffer(""), zmq::str_buffer(""), zmq::str_buffer(""),
               zmq::str_buffer("CURVE"), zmq::str_buffer("short")});
  ASSERT_EQ(reply.size(), 6u);
  EXPECT_EQ(reply[2], "400");
  EXPECT_EQ(zap_->denied(), 4);
  EXPECT_EQ(zap_->accepted(), 0);
}

TEST_F(ZapHandlerTest, OneHandlerPerContext) {
  absl::StatusOr<std::unique_ptr<ZapHandler>> second =
      ZapHandler::Start(context_, {allowed_.public_key}, nullptr);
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

}  // namespace
}  // namespace ponder
