#include "transport/sample_batch.h"

#include "gtest/gtest.h"
#include "transport/validation.h"

namespace ponder {
namespace {

TEST(SampleBatchTest, BuildsAValidBatchWithItsTotals) {
  ExperimentConfig config;
  absl::StatusOr<WireShape> shape = WireShape::For(config);
  ASSERT_TRUE(shape.ok());
  SampleBatchBuilder builder(
      {.sequence = 4, .episode = 3, .actor_index = 1, .weights_version = 9});
  builder.AddSample({{0.1f, 0.2f, 0.3f, 0.4f}, {0.25f, 0.75f}, 0.5f}, 8);
  builder.AddSample({{0.0f, 0.0f, 0.0f, 0.0f}, {1.0f, 0.0f}, -1.0f}, 4);
  builder.mutable_result()->set_finished(true);
  OperationCounts counts;
  counts.traces = 12;
  const proto::Envelope envelope = builder.Finish(counts);
  EXPECT_TRUE(ValidateEnvelope(envelope, *shape, Receiver::kLearner).ok());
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

}  // namespace
}  // namespace ponder
