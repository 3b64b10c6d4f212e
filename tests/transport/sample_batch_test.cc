#include "transport/sample_batch.h"

#include <vector>

#include "gtest/gtest.h"
#include "transport/convert.h"
#include "transport/validation.h"

namespace ponder {
namespace {

// The default experiment's: cartpole, time limit 200.
WireShape DefaultShape() {
  absl::StatusOr<WireShape> shape = WireShape::For(ExperimentConfig());
  EXPECT_TRUE(shape.ok()) << shape.status();
  return shape.value_or(WireShape());
}

TEST(SampleBatchTest, BuildsAValidBatchWithItsTotals) {
  const WireShape shape = DefaultShape();
  SampleBatchBuilder builder(
      {.sequence = 4, .episode = 3, .actor_index = 1, .weights_version = 9});
  builder.AddSample({{0.1f, 0.2f, 0.3f, 0.4f}, {0.25f, 0.75f}, 0.5f}, 8);
  builder.AddSample({{0.0f, 0.0f, 0.0f, 0.0f}, {1.0f, 0.0f}, -1.0f}, 4);
  builder.mutable_result()->set_total_return(2.0);
  builder.mutable_result()->set_finished(true);
  builder.mutable_result()->set_terminated(true);
  OperationCounts counts;
  counts.traces = 12;
  const proto::Envelope envelope = builder.Finish(counts);
  EXPECT_TRUE(ValidateEnvelope(envelope, shape, Receiver::kLearner).ok());
  const proto::SampleBatch& batch = envelope.sample_batch();
  EXPECT_EQ(batch.sequence(), 4u);
  EXPECT_EQ(batch.actor_index(), 1);
  EXPECT_EQ(batch.weights_version(), 9u);
  EXPECT_EQ(batch.result().length(), 2);
  EXPECT_DOUBLE_EQ(batch.result().traces_per_step(), 6.0);
  EXPECT_EQ(batch.counts().traces(), 12);
  EXPECT_EQ(batch.samples(1).value(), -1.0f);
  EXPECT_EQ(batch.samples(0).traces(), 8);
}

TEST(SampleBatchTest, SplitsALongEpisodeIntoConsecutiveParts) {
  const WireShape shape = DefaultShape();
  SampleBatchBuilder builder(
      {.sequence = 7, .episode = 2, .actor_index = 1, .weights_version = 4});
  for (int i = 0; i < 7; ++i) {
    builder.AddSample({{0.0f, 0.0f, 0.0f, 0.0f}, {1.0f, 0.0f}, 1.0f * i}, i);
  }
  builder.mutable_result()->set_total_return(7.0);
  builder.mutable_result()->set_finished(true);
  builder.mutable_result()->set_terminated(true);
  OperationCounts counts;
  counts.traces = 21;
  const std::vector<proto::Envelope> parts = builder.FinishInParts(counts, 3);
  ASSERT_EQ(parts.size(), 3u);  // 3 + 3 + 1
  for (int part = 0; part < 3; ++part) {
    const proto::SampleBatch& batch = parts[part].sample_batch();
    EXPECT_TRUE(ValidateEnvelope(parts[part], shape, Receiver::kLearner).ok())
        << part;
    EXPECT_EQ(batch.sequence(), 7u + part);
    EXPECT_EQ(batch.part(), part);
    EXPECT_EQ(batch.last_part(), part == 2);
    EXPECT_EQ(batch.has_result(), part == 2);
    EXPECT_EQ(batch.episode(), 2);
    EXPECT_EQ(batch.actor_index(), 1);
    EXPECT_EQ(batch.weights_version(), 4u);
    EXPECT_EQ(batch.counts().traces(), 21);
    EXPECT_EQ(batch.samples_size(), part == 2 ? 1 : 3);
    EXPECT_EQ(batch.samples(0).value(), 3.0f * part);
  }
  const proto::EpisodeResult& result = parts[2].sample_batch().result();
  EXPECT_EQ(result.length(), 7);
  EXPECT_DOUBLE_EQ(result.traces_per_step(), 3.0);
}

TEST(SampleBatchTest, AnEpisodeThatFitsIsOneLastPart) {
  SampleBatchBuilder builder({.sequence = 1});
  builder.AddSample({{0.0f, 0.0f, 0.0f, 0.0f}, {1.0f, 0.0f}, 1.0f}, 1);
  const std::vector<proto::Envelope> parts = builder.FinishInParts({}, 3);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].sample_batch().part(), 0);
  EXPECT_TRUE(parts[0].sample_batch().last_part());
  EXPECT_EQ(parts[0].sample_batch().result().length(), 1);
}

// A planning rule's loss weights reach the learner's Sample exactly; a
// sample at the default weights sends no weight fields, as before they
// existed, and an old peer's sample without them reads as weights 1.
TEST(SampleBatchTest, LossWeightsTravelAndDefaultsStayOffTheWire) {
  SampleBatchBuilder builder({.sequence = 1});
  Sample cheap{{0.0f, 0.0f, 0.0f, 0.0f}, {1.0f, 0.0f}, 1.0f};
  cheap.policy_weight = 0.0f;
  cheap.value_weight = 0.375f;
  builder.AddSample(cheap, 2);
  builder.AddSample({{0.0f, 0.0f, 0.0f, 0.0f}, {0.5f, 0.5f}, 1.0f}, 9);
  proto::Envelope parsed;
  ASSERT_TRUE(parsed.ParseFromString(builder.Finish({}).SerializeAsString()));
  const proto::SampleBatch& batch = parsed.sample_batch();
  ASSERT_EQ(batch.samples_size(), 2);
  const Sample cheap_back = FromProto(batch.samples(0));
  EXPECT_EQ(cheap_back.policy_weight, 0.0f);
  EXPECT_EQ(cheap_back.value_weight, 0.375f);
  EXPECT_FALSE(batch.samples(1).has_policy_weight());
  EXPECT_FALSE(batch.samples(1).has_value_weight());
  const Sample full_back = FromProto(batch.samples(1));
  EXPECT_EQ(full_back.policy_weight, 1.0f);
  EXPECT_EQ(full_back.value_weight, 1.0f);
}

}  // namespace
}  // namespace ponder
