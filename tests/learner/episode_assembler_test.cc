#include "learner/episode_assembler.h"

#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "settings/experiment_config.h"
#include "transport/sample_batch.h"
#include "transport/validation.h"

namespace ponder {
namespace {

class EpisodeAssemblerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    config_.env.options["time_limit"] = "10";
    absl::StatusOr<WireShape> shape = WireShape::For(config_);
    ASSERT_TRUE(shape.ok()) << shape.status();
    shape_ = *shape;
  }

  // A cartpole episode of `length` steps cut by the time limit of 10 (or
  // terminated before it), in parts of `per_part` samples.
  std::vector<proto::SampleBatch> Parts(int length, int per_part,
                                        int64_t episode = 0,
                                        uint64_t first_sequence = 1) const {
    SampleBatchBuilder builder(
        {.sequence = first_sequence, .episode = episode, .weights_version = 2});
    for (int i = 0; i < length; ++i) {
      builder.AddSample(
          {{0.01f * i, 0.0f, 0.0f, 0.0f}, {0.5f, 0.5f}, 10.0f - i}, 3);
    }
    builder.mutable_result()->set_total_return(length);
    builder.mutable_result()->set_finished(true);
    builder.mutable_result()->set_terminated(length < 10);
    std::vector<proto::SampleBatch> batches;
    for (const proto::Envelope& envelope :
         builder.FinishInParts(OperationCounts(), per_part)) {
      EXPECT_TRUE(ValidateEnvelope(envelope, shape_, Receiver::kLearner).ok());
      batches.push_back(envelope.sample_batch());
    }
    return batches;
  }

  ExperimentConfig config_;
  WireShape shape_;
};

TEST_F(EpisodeAssemblerTest, ASinglePartIsTheEpisodeItself) {
  EpisodeAssembler assembler(shape_);
  const std::vector<proto::SampleBatch> parts = Parts(4, 100);
  ASSERT_EQ(parts.size(), 1u);
  absl::StatusOr<const proto::SampleBatch*> episode =
      assembler.Add(0, parts[0]);
  ASSERT_TRUE(episode.ok()) << episode.status();
  EXPECT_EQ(*episode, &parts[0]);
}

TEST_F(EpisodeAssemblerTest, PutsThePartsTogetherInOrder) {
  EpisodeAssembler assembler(shape_);
  const std::vector<proto::SampleBatch> parts = Parts(10, 3, /*episode=*/5);
  ASSERT_EQ(parts.size(), 4u);  // 3 + 3 + 3 + 1
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    EXPECT_EQ(parts[i].sequence(), 1 + i);
    EXPECT_FALSE(parts[i].has_result());
    absl::StatusOr<const proto::SampleBatch*> none = assembler.Add(1, parts[i]);
    ASSERT_TRUE(none.ok()) << none.status();
    EXPECT_EQ(*none, nullptr);
  }
  EXPECT_EQ(assembler.pending_samples(), 9);
  absl::StatusOr<const proto::SampleBatch*> episode =
      assembler.Add(1, parts.back());
  ASSERT_TRUE(episode.ok()) << episode.status();
  ASSERT_NE(*episode, nullptr);
  const proto::SampleBatch& whole = **episode;
  EXPECT_EQ(whole.episode(), 5);
  EXPECT_EQ(whole.sequence(), 4u);
  ASSERT_EQ(whole.samples_size(), 10);
  for (int i = 0; i < 10; ++i) {
    EXPECT_FLOAT_EQ(whole.samples(i).value(), 10.0f - i);
  }
  EXPECT_EQ(whole.result().length(), 10);
  EXPECT_DOUBLE_EQ(whole.result().traces_per_step(), 3.0);
  EXPECT_EQ(assembler.pending_samples(), 0);
  // The next episode starts afresh.
  const std::vector<proto::SampleBatch> next = Parts(2, 3, 6, 5);
  EXPECT_EQ(*assembler.Add(1, next[0]), &next[0]);
}

TEST_F(EpisodeAssemblerTest, KeepsEachActorsPartsApart) {
  EpisodeAssembler assembler(shape_);
  const std::vector<proto::SampleBatch> a = Parts(10, 5);
  const std::vector<proto::SampleBatch> b = Parts(10, 5);
  EXPECT_EQ(*assembler.Add(0, a[0]), nullptr);
  EXPECT_EQ(*assembler.Add(1, b[0]), nullptr);
  EXPECT_NE(*assembler.Add(0, a[1]), nullptr);
  EXPECT_NE(*assembler.Add(1, b[1]), nullptr);
}

TEST_F(EpisodeAssemblerTest, RefusesPartsOutOfOrderOrForeign) {
  const std::vector<proto::SampleBatch> parts = Parts(10, 3);
  {
    EpisodeAssembler assembler(shape_);
    absl::StatusOr<const proto::SampleBatch*> orphan =
        assembler.Add(0, parts[1]);
    EXPECT_NE(orphan.status().message().find("without its earlier parts"),
              std::string::npos)
        << orphan.status();
  }
  {
    EpisodeAssembler assembler(shape_);
    ASSERT_TRUE(assembler.Add(0, parts[0]).ok());
    absl::StatusOr<const proto::SampleBatch*> skipped =
        assembler.Add(0, parts[2]);
    EXPECT_NE(skipped.status().message().find("out of order"),
              std::string::npos)
        << skipped.status();
    // The pending parts are gone: the rest no longer fits anywhere.
    EXPECT_EQ(assembler.pending_samples(), 0);
    EXPECT_FALSE(assembler.Add(0, parts[3]).ok());
  }
  {
    EpisodeAssembler assembler(shape_);
    ASSERT_TRUE(assembler.Add(0, parts[0]).ok());
    proto::SampleBatch foreign = parts[1];
    foreign.set_episode(9);
    EXPECT_NE(assembler.Add(0, foreign).status().message().find("belong"),
              std::string::npos);
  }
  {
    EpisodeAssembler assembler(shape_);
    ASSERT_TRUE(assembler.Add(0, parts[0]).ok());
    const std::vector<proto::SampleBatch> other = Parts(2, 3, 1, 2);
    EXPECT_NE(assembler.Add(0, other[0]).status().message().find("begins"),
              std::string::npos);
  }
}

TEST_F(EpisodeAssemblerTest, RefusesEpisodesBeyondTheTimeLimit) {
  EpisodeAssembler assembler(shape_);
  std::vector<proto::SampleBatch> parts = Parts(10, 4);  // 4 + 4 + 2
  ASSERT_TRUE(assembler.Add(0, parts[0]).ok());
  ASSERT_TRUE(assembler.Add(0, parts[1]).ok());
  proto::SampleBatch oversized = parts[2];
  for (int i = 0; i < 3; ++i) *oversized.add_samples() = parts[0].samples(0);
  absl::StatusOr<const proto::SampleBatch*> episode =
      assembler.Add(0, oversized);
  EXPECT_NE(episode.status().message().find("more than the time limit 10"),
            std::string::npos)
      << episode.status();
}

TEST_F(EpisodeAssemblerTest, ChecksTheAssembledEpisodeAgainstItsResult) {
  EpisodeAssembler assembler(shape_);
  std::vector<proto::SampleBatch> parts = Parts(10, 5);
  parts[1].mutable_result()->set_total_return(1e300);
  ASSERT_TRUE(assembler.Add(0, parts[0]).ok());
  absl::StatusOr<const proto::SampleBatch*> episode =
      assembler.Add(0, parts[1]);
  EXPECT_NE(episode.status().message().find("result.total_return"),
            std::string::npos)
      << episode.status();
}

}  // namespace
}  // namespace ponder
