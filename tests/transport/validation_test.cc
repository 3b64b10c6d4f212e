#include "transport/validation.h"

#include <cmath>
#include <limits>
#include <string>

#include "common/experiment_config.h"
#include "gtest/gtest.h"
#include "net/network.h"
#include "transport/convert.h"

namespace ponder {
namespace {

class ValidationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    absl::StatusOr<WireShape> shape = WireShape::For(ExperimentConfig());
    ASSERT_TRUE(shape.ok()) << shape.status();
    shape_ = *shape;
  }

  // A well-formed one-step cartpole episode.
  proto::Envelope Batch() const {
    return MakeEnvelope([](proto::Envelope* e) {
      proto::SampleBatch* batch = e->mutable_sample_batch();
      batch->set_sequence(1);
      proto::Sample* sample = batch->add_samples();
      for (float v : {0.1f, 0.2f, 0.3f, 0.4f}) sample->add_observation(v);
      sample->add_policy(0.25f);
      sample->add_policy(0.75f);
      sample->set_value(1.0f);
      sample->set_traces(8);
      batch->mutable_result()->set_length(1);
      batch->mutable_result()->set_finished(true);
    });
  }

  absl::Status ForLearner(const proto::Envelope& envelope) const {
    return DecodeEnvelope(envelope.SerializeAsString(), shape_,
                          Receiver::kLearner)
        .status();
  }
  absl::Status ForActor(const proto::Envelope& envelope) const {
    return DecodeEnvelope(envelope.SerializeAsString(), shape_,
                          Receiver::kActor)
        .status();
  }

  WireShape shape_;
};

TEST_F(ValidationTest, ShapeFollowsTheEnvironmentAndNetwork) {
  EXPECT_EQ(shape_.network.observation_size, 4);
  EXPECT_EQ(shape_.network.num_actions, 2);
  EXPECT_EQ(shape_.max_episode_steps, 200);
  EXPECT_GT(shape_.max_message_bytes, 4 * shape_.parameter_count);
  EXPECT_GT(shape_.socket_max_bytes, shape_.max_message_bytes);
}

TEST_F(ValidationTest, AcceptsAWellFormedBatch) {
  EXPECT_TRUE(ForLearner(Batch()).ok());
}

TEST_F(ValidationTest, RefusesGarbageVersionsAndEmptyEnvelopes) {
  EXPECT_FALSE(DecodeEnvelope("\x07garbage", shape_, Receiver::kLearner).ok());
  proto::Envelope envelope = Batch();
  envelope.set_protocol_version(proto::PROTOCOL_VERSION_UNSPECIFIED);
  EXPECT_FALSE(ForLearner(envelope).ok());
  envelope.set_protocol_version(static_cast<proto::ProtocolVersion>(99));
  EXPECT_FALSE(ForLearner(envelope).ok());
  EXPECT_FALSE(ForLearner(MakeEnvelope([](proto::Envelope*) {})).ok());
}

TEST_F(ValidationTest, RefusesOversizedMessages) {
  std::string big(shape_.max_message_bytes + 1, '\0');
  absl::Status status =
      DecodeEnvelope(big, shape_, Receiver::kLearner).status();
  EXPECT_NE(status.message().find("limit"), std::string::npos) << status;
}

TEST_F(ValidationTest, RefusesSizesThatDoNotMatch) {
  proto::Envelope envelope = Batch();
  envelope.mutable_sample_batch()->mutable_samples(0)->add_observation(0.5f);
  EXPECT_FALSE(ForLearner(envelope).ok());
  envelope = Batch();
  envelope.mutable_sample_batch()->mutable_samples(0)->add_policy(0.0f);
  EXPECT_FALSE(ForLearner(envelope).ok());
  envelope = Batch();
  envelope.mutable_sample_batch()->mutable_result()->set_length(2);
  EXPECT_FALSE(ForLearner(envelope).ok());
}

TEST_F(ValidationTest, RefusesNonFiniteAndOutOfRangeNumbers) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  proto::Envelope envelope = Batch();
  envelope.mutable_sample_batch()->mutable_samples(0)->set_value(nan);
  EXPECT_FALSE(ForLearner(envelope).ok());
  envelope = Batch();
  envelope.mutable_sample_batch()->mutable_samples(0)->set_policy(0, 0.5f);
  EXPECT_FALSE(ForLearner(envelope).ok());  // sums to 1.25
  envelope = Batch();
  envelope.mutable_sample_batch()->mutable_samples(0)->set_traces(-1);
  EXPECT_FALSE(ForLearner(envelope).ok());
  proto::Envelope ledger = MakeEnvelope([](proto::Envelope* e) {
    e->mutable_ledger_report()->mutable_wall()->set_plan(
        std::numeric_limits<double>::infinity());
  });
  EXPECT_FALSE(ForLearner(ledger).ok());
}

TEST_F(ValidationTest, EachSideAcceptsOnlyWhatTheOtherSends) {
  EXPECT_FALSE(ForActor(Batch()).ok());
  proto::Envelope stop = MakeEnvelope(
      [](proto::Envelope* e) { e->mutable_stop()->set_reason("done"); });
  EXPECT_TRUE(ForActor(stop).ok());
  EXPECT_FALSE(ForLearner(stop).ok());
}

TEST_F(ValidationTest, WeightsMustMatchTheNetworkAndTheirHash) {
  absl::StatusOr<PolicyValueNetwork> network =
      PolicyValueNetwork::Create(shape_.network, 3);
  ASSERT_TRUE(network.ok());
  proto::Envelope weights = MakeEnvelope([&](proto::Envelope* e) {
    *e->mutable_weights() = ToProto(network->parameters(), 5);
  });
  EXPECT_TRUE(ForActor(weights).ok());
  proto::Envelope tampered = weights;
  tampered.mutable_weights()->set_values(0, 0.123f);
  EXPECT_FALSE(ForActor(tampered).ok());
  proto::Envelope short_weights = weights;
  short_weights.mutable_weights()->mutable_values()->RemoveLast();
  EXPECT_FALSE(ForActor(short_weights).ok());
  EXPECT_EQ(FromProto(weights.weights()).values, network->parameters().values);
}

}  // namespace
}  // namespace ponder
