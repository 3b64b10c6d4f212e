// The training schedule survives a sample that overflows the loss: the
// update is skipped and counted, and training goes on.
#include "learner/training_schedule.h"

#include <memory>

#include "gtest/gtest.h"
#include "settings/experiment_config.h"
#include "transport/sample_batch.h"

namespace ponder {
namespace {

proto::SampleBatch Episode(int length, int huge_at) {
  SampleBatchBuilder builder({.sequence = 1});
  for (int i = 0; i < length; ++i) {
    builder.AddSample({{0.01f * i, 0.0f, 0.02f, 0.0f},
                       {0.5f, 0.5f},
                       i == huge_at ? 3e38f : 1.0f},
                      1);
  }
  builder.mutable_result()->set_finished(true);
  return builder.Finish({}).sample_batch();
}

std::unique_ptr<TrainingSchedule> Make(const ExperimentConfig& config) {
  absl::StatusOr<std::unique_ptr<TrainingSchedule>> training =
      TrainingSchedule::Create(
          config, {.observation_size = 4, .num_actions = 2, .hidden_units = 8},
          200);
  EXPECT_TRUE(training.ok()) << training.status();
  return *std::move(training);
}

TEST(TrainingScheduleTest, SyncCountsTheSkippedUpdateAndTrainsOn) {
  ExperimentConfig config;
  config.schedule = Schedule::kSync;
  std::unique_ptr<TrainingSchedule> training = Make(config);
  training->AddEpisode(Episode(40, 7), 0);
  ASSERT_TRUE(training->TrainOnEpisode().ok());
  // Every minibatch that held the huge sample was skipped: one in the pass
  // over the buffer, one in the pass over the episode.
  EXPECT_EQ(training->skipped_updates(), 2);
  EXPECT_EQ(training->updates(), 4);  // 16 + 24, twice
  const uint64_t version = training->parameters().version;
  EXPECT_EQ(version, 2u);
  training->AddEpisode(Episode(40, -1), 0);
  ASSERT_TRUE(training->TrainOnEpisode().ok());
  EXPECT_GT(training->parameters().version, version);
}

TEST(TrainingScheduleTest, AsyncCountsTheSkippedUpdateAndTrainsOn) {
  ExperimentConfig config;
  config.schedule = Schedule::kAsync;
  config.batch_size = 4;
  std::unique_ptr<TrainingSchedule> training = Make(config);
  proto::SampleBatch all_huge = Episode(4, 0);
  for (proto::Sample& sample : *all_huge.mutable_samples()) {
    sample.set_value(3e38f);
  }
  training->AddEpisode(all_huge, 0);
  ASSERT_TRUE(training->AsyncWorkDue());
  ASSERT_TRUE(training->Step(/*first_of_call=*/true).ok());
  EXPECT_EQ(training->skipped_updates(), 1);
  EXPECT_EQ(training->parameters().version, 0u);
  EXPECT_EQ(training->TakeLossesSincePublish().updates, 0);
}

}  // namespace
}  // namespace ponder
