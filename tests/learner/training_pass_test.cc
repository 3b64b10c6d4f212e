// The replay buffer and the end-of-episode training pass.
#include "learner/training_pass.h"

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "learner/replay_buffer.h"
#include "net/network.h"
#include "net/trainer.h"

namespace ponder {
namespace {

Sample MakeSample(int i) {
  const float x = static_cast<float>(i);
  return {{x * 0.1f, -x * 0.05f, 0.3f, 1.0f}, {0.25f, 0.75f}, x * 0.01f};
}

TEST(ReplayBuffer, KeepsTheNewestInOrder) {
  ReplayBuffer buffer(3);
  EXPECT_EQ(buffer.capacity(), 3u);
  for (int i = 0; i < 5; ++i) {
    buffer.Add(MakeSample(i));
    EXPECT_EQ(buffer.size(), std::min(i + 1, 3));
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(buffer.at(i).value, MakeSample(i + 2).value);
  }
  buffer.Add(MakeSample(5));
  EXPECT_EQ(buffer.at(0).value, MakeSample(3).value);
  EXPECT_EQ(buffer.at(2).value, MakeSample(5).value);
}

TEST(ReplayBuffer, DefaultsToThePapersCapacity) {
  EXPECT_EQ(ReplayBuffer().capacity(), 5000u);
  ReplayBuffer none(0);
  none.Add(MakeSample(1));
  EXPECT_EQ(none.size(), 0u);
}

TEST(MinibatchSizes, FoldsTheRemainderIntoTheLastBatch) {
  EXPECT_EQ(MinibatchSizes(37, 16), (std::vector<size_t>{16, 21}));
  EXPECT_EQ(MinibatchSizes(32, 16), (std::vector<size_t>{16, 16}));
  EXPECT_EQ(MinibatchSizes(5, 16), (std::vector<size_t>{5}));
  EXPECT_TRUE(MinibatchSizes(0, 16).empty());
  const std::vector<size_t> full = MinibatchSizes(5000, 16);
  EXPECT_EQ(full.size(), 312u);
  EXPECT_EQ(std::accumulate(full.begin(), full.end(), size_t{0}), 5000u);
  EXPECT_EQ(full.back(), 24u);
}

class TrainingPass : public ::testing::Test {
 protected:
  static PolicyValueNetwork Network() {
    return PolicyValueNetwork::Create(
               {.observation_size = 4, .num_actions = 2, .hidden_units = 16}, 7)
        .value();
  }
  void SetUp() override {
    for (int i = 0; i < 37; ++i) buffer_.Add(MakeSample(i));
    for (int i = 0; i < 10; ++i) episode_.push_back(MakeSample(100 + i));
  }
  ReplayBuffer buffer_{5000};
  std::vector<Sample> episode_;
};

// A crafted sample that overflows the loss (finite, so it passed the wire's
// checks before they knew the environment's ranges) costs its minibatch's
// update only: the pass counts the skip and trains on.
TEST_F(TrainingPass, SkipsTheMinibatchAHugeSampleSpoilsAndGoesOn) {
  PolicyValueNetwork network = Network();
  Trainer trainer({}, &network);
  std::mt19937_64 rng(3);
  episode_[4].value = 3e38f;
  absl::StatusOr<TrainingPassReport> report =
      RunEpisodeTrainingPass({}, buffer_, episode_, &trainer, &rng);
  ASSERT_TRUE(report.ok()) << report.status();
  EXPECT_EQ(report->updates, 3);
  EXPECT_EQ(report->skipped, 1);  // the episode's one minibatch
  EXPECT_EQ(trainer.steps(), 2);
  EXPECT_TRUE(std::isfinite(report->mean_loss));
  EXPECT_GT(report->mean_loss, 0.0);
}

TEST_F(TrainingPass, OnePassOverTheBufferThenOneOverTheEpisode) {
  PolicyValueNetwork network = Network();
  Trainer trainer({}, &network);
  std::mt19937_64 rng(3);
  absl::StatusOr<TrainingPassReport> report =
      RunEpisodeTrainingPass({}, buffer_, episode_, &trainer, &rng);
  ASSERT_TRUE(report.ok()) << report.status();
  EXPECT_EQ(report->updates, 2 + 1);  // 16 + 21, then 10
  EXPECT_EQ(trainer.steps(), 3);
  EXPECT_GT(report->mean_loss, 0.0);
  EXPECT_NEAR(report->mean_loss,
              0.5 * report->mean_value_loss + report->mean_policy_loss, 1e-5);
}

TEST_F(TrainingPass, MatchesAHandRolledPass) {
  PolicyValueNetwork network = Network();
  Trainer trainer({}, &network);
  std::mt19937_64 rng(11);
  ASSERT_TRUE(
      RunEpisodeTrainingPass({}, buffer_, episode_, &trainer, &rng).ok());

  PolicyValueNetwork by_hand = Network();
  Trainer hand_trainer({}, &by_hand);
  std::mt19937_64 hand_rng(11);
  std::vector<const Sample*> all;
  for (size_t i = 0; i < buffer_.size(); ++i) all.push_back(&buffer_.at(i));
  std::shuffle(all.begin(), all.end(), hand_rng);
  ASSERT_TRUE(hand_trainer.Update(absl::MakeConstSpan(all.data(), 16)).ok());
  ASSERT_TRUE(hand_trainer.Update(absl::MakeConstSpan(all.data() + 16, 21)).ok());
  std::vector<const Sample*> last;
  for (const Sample& sample : episode_) last.push_back(&sample);
  std::shuffle(last.begin(), last.end(), hand_rng);
  ASSERT_TRUE(hand_trainer.Update(last).ok());

  EXPECT_EQ(network.parameters().values, by_hand.parameters().values);
}

TEST_F(TrainingPass, ShuffleSeedDecidesTheTrajectory) {
  auto train = [&](uint64_t seed) {
    PolicyValueNetwork network = Network();
    Trainer trainer({}, &network);
    std::mt19937_64 rng(seed);
    EXPECT_TRUE(
        RunEpisodeTrainingPass({}, buffer_, episode_, &trainer, &rng).ok());
    return network.parameters().ContentHash();
  };
  EXPECT_EQ(train(5), train(5));
  EXPECT_NE(train(5), train(6));
}

TEST_F(TrainingPass, ErrorsAreReported) {
  PolicyValueNetwork network = Network();
  Trainer trainer({}, &network);
  std::mt19937_64 rng(1);
  EXPECT_EQ(RunEpisodeTrainingPass({.batch_size = 0}, buffer_, episode_,
                                   &trainer, &rng)
                .status()
                .code(),
            absl::StatusCode::kInvalidArgument);
  episode_[3].observation.pop_back();  // a malformed sample
  EXPECT_FALSE(
      RunEpisodeTrainingPass({}, buffer_, episode_, &trainer, &rng).ok());
  ReplayBuffer empty;
  absl::StatusOr<TrainingPassReport> nothing =
      RunEpisodeTrainingPass({}, empty, {}, &trainer, &rng);
  ASSERT_TRUE(nothing.ok());
  EXPECT_EQ(nothing->updates, 0);
}

}  // namespace
}  // namespace ponder
