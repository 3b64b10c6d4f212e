#include "transport/validation.h"

#include <cmath>
#include <limits>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "net/network.h"
#include "settings/experiment_config.h"
#include "transport/convert.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

class ValidationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    absl::StatusOr<WireShape> shape = WireShape::For(ExperimentConfig());
    ASSERT_TRUE(shape.ok()) << shape.status();
    shape_ = *shape;
  }

  // A well-formed one-step cartpole episode: the pole fell at once.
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
      batch->set_last_part(true);
      batch->mutable_result()->set_length(1);
      batch->mutable_result()->set_finished(true);
      batch->mutable_result()->set_terminated(true);
      batch->mutable_result()->set_total_return(1.0);
      batch->mutable_result()->set_traces_per_step(8.0);
    });
  }

  // The refusal of `envelope` on the learner's side.
  std::string Refusal(const proto::Envelope& envelope) const {
    return std::string(ForLearner(envelope).message());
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

// A Start's replay depths travel whole and arrive as they were sent; depths
// below the one step a trace takes, or a ramp that ends before it starts,
// are refused.
TEST_F(ValidationTest, StartsReplayDepthsRoundTripAndMustBeDepths) {
  ChargeRates rates;
  rates.replay_path = true;
  rates.replay_depth =
      ReplayDepth{.start = 1.5, .end = 4.5, .ramp_from = 10, .ramp_to = 20};
  const auto start = [&](const ChargeRates& sent) {
    return MakeEnvelope([&](proto::Envelope* e) {
      e->mutable_start()->set_budget_kind(proto::BUDGET_KIND_MODELED);
      e->mutable_start()->set_remaining_seconds(10.0);
      ToProto(sent, e->mutable_start()->mutable_rates());
    });
  };
  const proto::Envelope good = start(rates);
  EXPECT_TRUE(ForActor(good).ok()) << ForActor(good);
  const ChargeRates back = FromProto(good.start().rates());
  ASSERT_TRUE(back.replay_depth.has_value());
  EXPECT_EQ(back.replay_depth->start, 1.5);
  EXPECT_EQ(back.replay_depth->end, 4.5);
  EXPECT_EQ(back.replay_depth->ramp_from, 10.0);
  EXPECT_EQ(back.replay_depth->ramp_to, 20.0);
  EXPECT_FALSE(
      FromProto(start(ChargeRates()).start().rates()).replay_depth.has_value());
  for (const ReplayDepth& bad :
       {ReplayDepth{.start = 0.5, .end = 2, .ramp_from = 0, .ramp_to = 1},
        ReplayDepth{
            .start = 1, .end = std::nan(""), .ramp_from = 0, .ramp_to = 1},
        ReplayDepth{.start = 1, .end = 2, .ramp_from = 5, .ramp_to = 1},
        ReplayDepth{.start = 1, .end = 2, .ramp_from = -1, .ramp_to = 1}}) {
    rates.replay_depth = bad;
    EXPECT_THAT(ForActor(start(rates)).message(),
                HasSubstr("start.rates.replay_depth is not a valid depth"));
  }
}

TEST_F(ValidationTest, LossWeightsMustBeInTheUnitInterval) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (float bad :
       {nan, -0.25f, 1.5f, std::numeric_limits<float>::infinity()}) {
    proto::Envelope envelope = Batch();
    envelope.mutable_sample_batch()->mutable_samples(0)->set_policy_weight(bad);
    EXPECT_THAT(Refusal(envelope), HasSubstr("policy_weight")) << bad;
    envelope = Batch();
    envelope.mutable_sample_batch()->mutable_samples(0)->set_value_weight(bad);
    EXPECT_THAT(Refusal(envelope), HasSubstr("value_weight")) << bad;
  }
  for (float good : {0.0f, 0.5f, 1.0f}) {
    proto::Envelope envelope = Batch();
    envelope.mutable_sample_batch()->mutable_samples(0)->set_policy_weight(
        good);
    envelope.mutable_sample_batch()->mutable_samples(0)->set_value_weight(good);
    EXPECT_TRUE(ForLearner(envelope).ok()) << good;
  }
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

TEST_F(ValidationTest, TheMessageLimitIsAConstantNoSettingRaises) {
  ExperimentConfig config;
  config.env.options["time_limit"] = "1000000";
  absl::StatusOr<WireShape> shape = WireShape::For(config);
  ASSERT_TRUE(shape.ok()) << shape.status();
  EXPECT_EQ(shape->max_message_bytes, kMaxMessageBytes);
  EXPECT_EQ(shape->socket_max_bytes, shape_.socket_max_bytes);
  EXPECT_LT(shape->max_part_samples, 1000000);
  // A part of max_part_samples samples, all at their widest, still fits.
  proto::Envelope envelope = Batch();
  proto::SampleBatch* batch = envelope.mutable_sample_batch();
  batch->clear_result();
  batch->set_last_part(false);
  const proto::Sample sample = batch->samples(0);
  for (int i = 1; i < shape->max_part_samples; ++i) {
    *batch->add_samples() = sample;
  }
  for (proto::Sample& s : *batch->mutable_samples()) {
    s.set_traces(2000000000);  // the longest varint a count takes
  }
  EXPECT_LE(envelope.ByteSizeLong(), kMaxMessageBytes);
  EXPECT_TRUE(ValidateEnvelope(envelope, *shape, Receiver::kLearner).ok());
  *batch->add_samples() = sample;
  EXPECT_THAT(
      std::string(
          ValidateEnvelope(envelope, *shape, Receiver::kLearner).message()),
      HasSubstr("one message may carry"));
}

TEST_F(ValidationTest, RefusesANetworkWhoseWeightsDoNotFitInAMessage) {
  ExperimentConfig config;
  config.hidden_units = 2048;
  config.hidden_layers = 2;
  absl::StatusOr<WireShape> shape = WireShape::For(config);
  EXPECT_THAT(std::string(shape.status().message()),
              HasSubstr("exceed the message size limit"));
}

TEST_F(ValidationTest, ObservationsMustLieInTheEnvironmentsRanges) {
  proto::Envelope envelope = Batch();
  envelope.mutable_sample_batch()->mutable_samples(0)->set_observation(0,
                                                                       3e38f);
  EXPECT_THAT(Refusal(envelope), HasSubstr("sample 0 observation[0] = 3e+38 "
                                           "outside [-4.80005"));
  // The velocities are unbounded in the original, finite and sane here.
  envelope = Batch();
  envelope.mutable_sample_batch()->mutable_samples(0)->set_observation(1,
                                                                       -3e38f);
  EXPECT_THAT(Refusal(envelope), HasSubstr("observation[1] = -3e+38 outside "
                                           "[-1e+06, 1e+06]"));
  envelope.mutable_sample_batch()->mutable_samples(0)->set_observation(1,
                                                                       -9e5f);
  EXPECT_TRUE(ForLearner(envelope).ok());
  // The rounding of a bound to float32 is not a refusal: mountaincar's
  // position -1.2 is -1.20000005 as a float.
  ExperimentConfig config;
  config.env = {"mountaincar", {}};
  WireShape mountaincar = *WireShape::For(config);
  EXPECT_TRUE(mountaincar.observation_bounds[0].Contains(-1.2f));
  EXPECT_TRUE(mountaincar.observation_bounds[1].Contains(0.07f));
  EXPECT_FALSE(mountaincar.observation_bounds[1].Contains(0.071f));
}

TEST_F(ValidationTest, ValuesMustBeReturnsAnEpisodeCouldApproach) {
  proto::Envelope envelope = Batch();
  envelope.mutable_sample_batch()->mutable_samples(0)->set_value(3e38f);
  EXPECT_THAT(Refusal(envelope),
              HasSubstr("sample 0 value = 3e+38 outside [-200000, 200200]"));
  // The paper's search targets drift far past the longest return; honest
  // ones are accepted.
  envelope.mutable_sample_batch()->mutable_samples(0)->set_value(1500.0f);
  EXPECT_TRUE(ForLearner(envelope).ok());
  envelope.mutable_sample_batch()->mutable_samples(0)->set_value(-480.0f);
  EXPECT_TRUE(ForLearner(envelope).ok());
}

TEST_F(ValidationTest, TheResultMustSummariseItsSamples) {
  proto::Envelope envelope = Batch();
  proto::EpisodeResult* result =
      envelope.mutable_sample_batch()->mutable_result();
  result->set_total_return(1e300);
  EXPECT_THAT(Refusal(envelope),
              HasSubstr("result.total_return = 1e+300 outside [0.99999, "
                        "1.00001] (the reward range"));
  result->set_total_return(1.0);
  result->set_traces_per_step(9.0);
  EXPECT_THAT(Refusal(envelope),
              HasSubstr("traces_per_step 9 is not the samples' mean of 8"));
  result->set_traces_per_step(8.0);
  result->set_terminated(false);  // finished by a time limit of 200 at 1?
  EXPECT_THAT(Refusal(envelope),
              HasSubstr("finished by the time limit at length 1, the time "
                        "limit is 200"));
  result->set_finished(false);
  EXPECT_TRUE(ForLearner(envelope).ok());  // cut by the deadline
  result->set_terminated(true);
  EXPECT_THAT(Refusal(envelope), HasSubstr("terminated but not finished"));
}

TEST_F(ValidationTest, AnEpisodeAtTheTimeLimitIsFinished) {
  ExperimentConfig config;
  config.env.options["time_limit"] = "3";
  const WireShape shape = *WireShape::For(config);
  proto::Envelope envelope = Batch();
  proto::SampleBatch* batch = envelope.mutable_sample_batch();
  for (int i = 0; i < 2; ++i) *batch->add_samples() = batch->samples(0);
  batch->mutable_result()->set_length(3);
  batch->mutable_result()->set_total_return(3.0);
  batch->mutable_result()->set_terminated(false);
  EXPECT_TRUE(ValidateEnvelope(envelope, shape, Receiver::kLearner).ok());
  batch->mutable_result()->set_finished(false);
  EXPECT_THAT(
      std::string(
          ValidateEnvelope(envelope, shape, Receiver::kLearner).message()),
      HasSubstr("finished is false at length 3, the time limit"));
}

TEST_F(ValidationTest, ReturnTargetsMustBeTheRewardsLeft) {
  ExperimentConfig config;
  config.value_target = ValueTarget::kReturn;
  config.env.options["time_limit"] = "3";
  const WireShape shape = *WireShape::For(config);
  proto::Envelope envelope = Batch();
  proto::SampleBatch* batch = envelope.mutable_sample_batch();
  for (int i = 0; i < 2; ++i) *batch->add_samples() = batch->samples(0);
  for (int i = 0; i < 3; ++i) batch->mutable_samples(i)->set_value(3 - i);
  batch->mutable_result()->set_length(3);
  batch->mutable_result()->set_total_return(3.0);
  EXPECT_TRUE(ValidateEnvelope(envelope, shape, Receiver::kLearner).ok());
  batch->mutable_samples(1)->set_value(40.0f);
  EXPECT_THAT(
      std::string(
          ValidateEnvelope(envelope, shape, Receiver::kLearner).message()),
      HasSubstr("sample 1 return target = 40 outside"));
  // An episode cut short keeps the search's targets.
  batch->mutable_result()->set_finished(false);
  batch->mutable_result()->set_terminated(false);
  batch->mutable_result()->set_length(2);
  batch->mutable_result()->set_total_return(2.0);
  batch->mutable_samples()->RemoveLast();
  EXPECT_TRUE(ValidateEnvelope(envelope, shape, Receiver::kLearner).ok());
}

TEST_F(ValidationTest, OnlyTheLastPartCarriesTheResult) {
  proto::Envelope envelope = Batch();
  envelope.mutable_sample_batch()->set_last_part(false);
  EXPECT_THAT(Refusal(envelope),
              HasSubstr("carries a result but is not the last part"));
  envelope.mutable_sample_batch()->clear_result();
  EXPECT_TRUE(ForLearner(envelope).ok());  // the first part of several
  envelope.mutable_sample_batch()->set_part(-1);
  EXPECT_THAT(Refusal(envelope), HasSubstr("part -1 outside [0, 200]"));
}

}  // namespace
}  // namespace ponder
