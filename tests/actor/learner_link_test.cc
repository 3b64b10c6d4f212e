// The actor's link driven over inproc:// by a test playing the learner, on a
// simulated clock.
#include "actor/learner_link.h"

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "absl/strings/str_cat.h"
#include "gtest/gtest.h"
#include "transport/convert.h"
#include "transport/sample_batch.h"
#include "transport/validation.h"

namespace ponder {
namespace {

OperationCounts Traces(int64_t traces) {
  OperationCounts counts;
  counts.traces = traces;
  return counts;
}

class LearnerLinkTest : public testing::Test {
 protected:
  void SetUp() override {
    config_.env = {"cartpole", {}};
    config_.hidden_units = 8;
    config_.hidden_layers = 1;
    absl::StatusOr<WireShape> shape = WireShape::For(config_);
    ASSERT_TRUE(shape.ok());
    shape_ = *shape;
    static std::atomic<int> next{0};
    options_.connect = absl::StrCat("inproc://learner-link-", next++);
    absl::StatusOr<std::unique_ptr<Socket>> learner =
        Socket::Bind(options_.connect, shape_.socket_max_bytes);
    ASSERT_TRUE(learner.ok());
    learner_ = *std::move(learner);
    absl::StatusOr<std::unique_ptr<Socket>> actor =
        Socket::Connect(options_.connect, "actor-id", shape_.socket_max_bytes);
    ASSERT_TRUE(actor.ok());
    actor_ = *std::move(actor);
    link_ = std::make_unique<LearnerLink>(options_, config_, shape_,
                                          actor_.get(), &clock_, &ledger_);
  }

  // The next message the learner side receives, decoded.
  proto::Envelope LearnerReceives() {
    for (int i = 0; i < 100; ++i) {
      absl::StatusOr<std::optional<RawMessage>> raw = learner_->Receive(0.05);
      if (raw.ok() && raw->has_value()) {
        absl::StatusOr<proto::Envelope> envelope =
            DecodeEnvelope((*raw)->payload, shape_, Receiver::kLearner);
        EXPECT_TRUE(envelope.ok()) << envelope.status();
        return envelope.ok() ? *envelope : proto::Envelope();
      }
    }
    ADD_FAILURE() << "the actor sent nothing";
    return proto::Envelope();
  }

  void LearnerSends(const proto::Envelope& envelope) {
    ASSERT_TRUE(learner_->SendTo("actor-id", envelope).ok());
  }

  // The handshake, with a thread answering the Hello with `answer`.
  absl::Status HandshakeAnswered(const proto::Envelope& answer) {
    std::thread learner([&] {
      proto::Envelope hello = LearnerReceives();
      EXPECT_TRUE(hello.has_hello());
      EXPECT_EQ(hello.hello().settings_hash(), config_.SettingsHash());
      LearnerSends(answer);
    });
    absl::Status status = link_->Handshake("a1", [] { return false; });
    learner.join();
    return status;
  }

  ExperimentConfig config_;
  WireShape shape_;
  LearnerLinkOptions options_;
  SimulatedClock clock_;
  TimeLedger ledger_{&clock_};
  std::unique_ptr<Socket> learner_;
  std::unique_ptr<Socket> actor_;
  std::unique_ptr<LearnerLink> link_;
};

proto::Envelope Welcome(int index) {
  return MakeEnvelope([&](proto::Envelope* e) {
    e->mutable_welcome()->set_actor_index(index);
    e->mutable_welcome()->set_schedule(proto::SCHEDULE_SYNC);
  });
}

TEST_F(LearnerLinkTest, HandshakeTakesTheWelcome) {
  ASSERT_TRUE(HandshakeAnswered(Welcome(3)).ok());
  EXPECT_EQ(link_->welcome().actor_index(), 3);
  EXPECT_FALSE(link_->started());
}

TEST_F(LearnerLinkTest, ARefusalEndsTheHandshakeWithItsReason) {
  absl::Status status = HandshakeAnswered(MakeEnvelope([](proto::Envelope* e) {
    e->mutable_refusal()->set_reason("setting n_mcts differs");
    e->mutable_refusal()->set_setting("n_mcts");
  }));
  EXPECT_TRUE(absl::IsFailedPrecondition(status)) << status;
  EXPECT_NE(status.message().find("n_mcts"), std::string::npos);
}

TEST_F(LearnerLinkTest, NoLearnerGivesUpAfterTheConnectTimeout) {
  // Time moves only when the handshake looks at `interrupted`.
  absl::Status status = link_->Handshake("a1", [this] {
    clock_.AdvanceWall(10.0);
    return false;
  });
  EXPECT_TRUE(absl::IsDeadlineExceeded(status)) << status;
  EXPECT_NE(status.message().find(options_.connect), std::string::npos);
}

TEST_F(LearnerLinkTest, StartAcksAndStopAreRecorded) {
  ASSERT_TRUE(HandshakeAnswered(Welcome(0)).ok());
  ChargeRates rates;
  rates.trace = 0.5;
  LearnerSends(MakeEnvelope([&](proto::Envelope* e) {
    e->mutable_start()->set_budget_kind(proto::BUDGET_KIND_MODELED);
    e->mutable_start()->set_remaining_seconds(100.0);
    ToProto(rates, e->mutable_start()->mutable_rates());
  }));
  ASSERT_TRUE(link_->Pump(0.5).ok());
  ASSERT_TRUE(link_->started());
  EXPECT_EQ(link_->budget().kind(), BudgetKind::kModeled);
  ASSERT_NE(link_->budget().prices(), nullptr);
  EXPECT_EQ(link_->budget().prices()->rates.trace, 0.5);
  // 100 s left, at 0.5 s a trace.
  EXPECT_FALSE(link_->budget().ShareSpent(Traces(199)));
  EXPECT_TRUE(link_->budget().ShareSpent(Traces(200)));

  SampleBatchBuilder builder({.sequence = 1});
  ASSERT_TRUE(link_->SendBatch(builder.Finish({}), /*modeled=*/30.0).ok());
  EXPECT_EQ(link_->unacked_batches(), 1);
  EXPECT_TRUE(LearnerReceives().has_sample_batch());
  LearnerSends(MakeEnvelope([](proto::Envelope* e) {
    e->mutable_sample_ack()->set_sequence(1);
    e->mutable_sample_ack()->set_weights_version(4);
    e->mutable_sample_ack()->set_remaining_seconds(50.0);
  }));
  ASSERT_TRUE(link_->Pump(0.5).ok());
  EXPECT_EQ(link_->unacked_batches(), 0);
  EXPECT_EQ(link_->required_version(), 4u);
  // The learner counted this actor as of the batch: 30 s then, 50 s left.
  EXPECT_FALSE(link_->budget().ShareSpent(Traces(159)));
  EXPECT_TRUE(link_->budget().ShareSpent(Traces(160)));

  LearnerSends(MakeEnvelope(
      [](proto::Envelope* e) { e->mutable_stop()->set_reason("done"); }));
  ASSERT_TRUE(link_->Pump(0.5).ok());
  ASSERT_TRUE(link_->stopped());
  EXPECT_EQ(link_->stop_reason(), "done");
}

TEST_F(LearnerLinkTest, AWallStartIsADeadlineOnTheActorsClock) {
  ASSERT_TRUE(HandshakeAnswered(Welcome(0)).ok());
  EXPECT_FALSE(link_->budget().ShareSpent(Traces(0)));  // not started
  LearnerSends(MakeEnvelope([&](proto::Envelope* e) {
    e->mutable_start()->set_budget_kind(proto::BUDGET_KIND_WALL);
    e->mutable_start()->set_remaining_seconds(5.0);
  }));
  ASSERT_TRUE(link_->Pump(0.5).ok());
  ASSERT_TRUE(link_->started());
  EXPECT_EQ(link_->budget().prices(), nullptr);
  EXPECT_FALSE(link_->budget().ShareSpent(Traces(1000000)));
  clock_.AdvanceWall(5.0);
  EXPECT_TRUE(link_->budget().ShareSpent(Traces(0)));
}

TEST_F(LearnerLinkTest, ASilentLearnerIsPingedThenGivenUp) {
  ASSERT_TRUE(HandshakeAnswered(Welcome(0)).ok());
  clock_.AdvanceWall(options_.ping_after_s + 0.5);
  ASSERT_TRUE(link_->Pump(0.0).ok());
  EXPECT_TRUE(LearnerReceives().has_ping());
  clock_.AdvanceWall(options_.learner_timeout_s);
  absl::Status status = link_->Pump(0.0);
  EXPECT_TRUE(absl::IsUnavailable(status)) << status;
}

TEST_F(LearnerLinkTest, BadMessagesAreCountedNotFatal) {
  ASSERT_TRUE(HandshakeAnswered(Welcome(0)).ok());
  proto::Envelope wrong = Welcome(0);
  wrong.set_protocol_version(proto::PROTOCOL_VERSION_UNSPECIFIED);
  LearnerSends(wrong);
  ASSERT_TRUE(link_->Pump(0.5).ok());
  EXPECT_EQ(link_->bad_messages(), 1);
}

}  // namespace
}  // namespace ponder
