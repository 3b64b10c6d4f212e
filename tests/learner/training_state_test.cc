// TrainingSchedule::SaveState and LoadState: a schedule loaded from another's
// state trains on as that one would, and bad files are refused clearly.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/file_util.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "learner/training_schedule.h"
#include "learner/training_state_file.h"
#include "proto/checkpoint.pb.h"
#include "tests/net/test_util.h"
#include "transport/convert.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

constexpr NetworkOptions kShape{.observation_size = 4,
                                .num_actions = 2,
                                .hidden_units = 8,
                                .hidden_layers = 1};
constexpr int kEpisodeSteps = 12;

// Small enough that the replay buffer wraps within a few episodes and async
// training publishes several times per test.
ExperimentConfig SmallConfig(Schedule schedule) {
  ExperimentConfig config;
  config.seed = 5;
  config.schedule = schedule;
  config.batch_size = 4;
  config.replay_capacity = 30;
  config.updates_per_sample = 0.75;
  config.publish_every = 7;
  config.max_weights_lag = 2;
  return config;
}

// Episode e: 7 to 11 random samples, every third one ended by the
// environment; with version = e, every fourth is planned with weights 3
// versions old, too stale for async training. In every third episode from
// the second, every other sample has loss weights (a cheap search's).
proto::SampleBatch Episode(int e) {
  proto::SampleBatch batch;
  for (const Sample& sample : RandomSamples(kShape, 7 + e % 5, 100 + e)) {
    proto::Sample* out = batch.add_samples();
    out->mutable_observation()->Add(sample.observation.begin(),
                                    sample.observation.end());
    out->mutable_policy()->Add(sample.policy.begin(), sample.policy.end());
    out->set_value(sample.value);
    if (e % 3 == 1 && batch.samples_size() % 2 == 0) {
      out->set_policy_weight(0.0f);
      out->set_value_weight(0.5f);
    }
  }
  batch.mutable_result()->set_terminated(e % 3 == 0);
  batch.set_weights_version(static_cast<uint64_t>(e % 4 == 3 ? e - 3 : e));
  return batch;
}

// What a schedule shows after each episode's training.
struct Observed {
  int64_t dropped = 0;
  std::vector<LossMeans> published;  // TakeLossesSincePublish's results
  OperationCounts counts;
  int64_t samples_accepted = 0;
  double terminated_share = 0.0;
  size_t buffered = 0;
  Parameters parameters;
};

void ExpectSame(const Observed& a, const Observed& b) {
  EXPECT_EQ(a.dropped, b.dropped);
  ASSERT_EQ(a.published.size(), b.published.size());
  for (size_t i = 0; i < a.published.size(); ++i) {
    EXPECT_EQ(a.published[i].updates, b.published[i].updates);
    EXPECT_EQ(a.published[i].loss, b.published[i].loss);
    EXPECT_EQ(a.published[i].value_loss, b.published[i].value_loss);
    EXPECT_EQ(a.published[i].policy_loss, b.published[i].policy_loss);
  }
  EXPECT_EQ(a.counts, b.counts);
  EXPECT_EQ(a.samples_accepted, b.samples_accepted);
  EXPECT_EQ(a.terminated_share, b.terminated_share);
  EXPECT_EQ(a.buffered, b.buffered);
  EXPECT_EQ(a.parameters.version, b.parameters.version);
  EXPECT_EQ(a.parameters.values, b.parameters.values);
}

std::unique_ptr<TrainingSchedule> Make(const ExperimentConfig& config,
                                       const NetworkOptions& shape = kShape) {
  absl::StatusOr<std::unique_ptr<TrainingSchedule>> training =
      TrainingSchedule::Create(config, shape, kEpisodeSteps);
  EXPECT_TRUE(training.ok()) << training.status();
  return training.ok() ? *std::move(training) : nullptr;
}

// Training on episode e as the learner session does it: sync publishes
// every other episode (so losses are pending at some saves), async when due.
void Train(TrainingSchedule& training, int e, Observed* observed) {
  if (training.sync()) {
    ASSERT_TRUE(training.TrainOnEpisode().ok());
    if (e % 2 == 1) {
      observed->published.push_back(training.TakeLossesSincePublish());
    }
  } else {
    for (bool first = true; training.AsyncWorkDue(); first = false) {
      ASSERT_TRUE(training.Step(first).ok());
      if (training.PublishDue()) {
        observed->published.push_back(training.TakeLossesSincePublish());
      }
    }
  }
  observed->counts = training.counts();
  observed->samples_accepted = training.samples_accepted();
  observed->terminated_share = training.replay_terminated_share();
  observed->buffered = training.buffer().size();
  observed->parameters = training.parameters();
}

Observed AddEpisode(TrainingSchedule& training, int e) {
  Observed observed;
  observed.dropped = training.AddEpisode(Episode(e), static_cast<uint64_t>(e));
  return observed;
}

std::vector<Observed> TrainEpisodes(TrainingSchedule& training, int first,
                                    int count) {
  std::vector<Observed> observed;
  for (int e = first; e < first + count; ++e) {
    observed.push_back(AddEpisode(training, e));
    Train(training, e, &observed.back());
  }
  return observed;
}

void ExpectSameRuns(const std::vector<Observed>& a,
                    const std::vector<Observed>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE(i);
    ExpectSame(a[i], b[i]);
  }
}

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "/" + name;
}

class TrainingStateTest : public ::testing::TestWithParam<Schedule> {};

// The key property for resuming a run: train K episodes, save, train M more;
// a fresh schedule of the same config that loads the state and trains the
// same M episodes gets the same losses, counts and parameters, to the bit.
TEST_P(TrainingStateTest, LoadedScheduleTrainsOnExactlyAsTheOriginal) {
  constexpr int kBefore = 9, kAfter = 8;
  const ExperimentConfig config = SmallConfig(GetParam());
  const std::string path = TempPath("resume.state");
  std::unique_ptr<TrainingSchedule> original = Make(config);
  TrainEpisodes(*original, 0, kBefore);
  ASSERT_TRUE(original->SaveState(path).ok());
  const std::vector<Observed> expected =
      TrainEpisodes(*original, kBefore, kAfter);
  if (!original->sync()) {
    // The stale episodes were dropped and the buffer wrapped, so the test
    // covers both.
    int64_t dropped = 0;
    for (const Observed& observed : expected) dropped += observed.dropped;
    EXPECT_GT(dropped, 0);
  }
  EXPECT_EQ(expected.back().buffered, 30u);

  std::unique_ptr<TrainingSchedule> resumed = Make(config);
  ASSERT_TRUE(resumed->LoadState(path).ok());
  ExpectSameRuns(TrainEpisodes(*resumed, kBefore, kAfter), expected);

  // Without the state, the same episodes train differently.
  std::unique_ptr<TrainingSchedule> fresh = Make(config);
  EXPECT_NE(TrainEpisodes(*fresh, kBefore, kAfter).back().parameters.values,
            expected.back().parameters.values);
}

// Saved between AddEpisode and TrainOnEpisode, the state carries the episode
// the pass still has to train on.
TEST_P(TrainingStateTest, SavesTheEpisodeAddedLast) {
  const ExperimentConfig config = SmallConfig(GetParam());
  const std::string path = TempPath("mid.state");
  std::unique_ptr<TrainingSchedule> original = Make(config);
  TrainEpisodes(*original, 0, 4);
  Observed expected = AddEpisode(*original, 4);
  ASSERT_TRUE(original->SaveState(path).ok());
  Train(*original, 4, &expected);

  std::unique_ptr<TrainingSchedule> resumed = Make(config);
  ASSERT_TRUE(resumed->LoadState(path).ok());
  Observed replayed;
  replayed.dropped = expected.dropped;  // AddEpisode ran before the save
  Train(*resumed, 4, &replayed);
  ExpectSame(replayed, expected);
}

INSTANTIATE_TEST_SUITE_P(Schedules, TrainingStateTest,
                         ::testing::Values(Schedule::kSync, Schedule::kAsync),
                         [](const auto& info) {
                           return std::string(ScheduleName(info.param));
                         });

// A saved state and a fresh schedule whose refused loads must leave it as it
// was.
class TrainingStateRefusalTest : public ::testing::Test {
 protected:
  void SetUp() override {
    saved_ = Make(config_);
    TrainEpisodes(*saved_, 0, 5);
    ASSERT_TRUE(saved_->SaveState(path_).ok());
    absl::StatusOr<std::string> bytes = ReadFile(path_);
    ASSERT_TRUE(bytes.ok());
    bytes_ = *std::move(bytes);
  }

  void ExpectRefused(const std::string& path, absl::StatusCode code,
                     const std::string& message, const ExperimentConfig& config,
                     const NetworkOptions& shape = kShape) {
    std::unique_ptr<TrainingSchedule> target = Make(config, shape);
    TrainEpisodes(*target, 20, 2);
    const Parameters before = target->parameters();
    const OperationCounts counts = target->counts();
    const absl::Status status = target->LoadState(path);
    EXPECT_EQ(status.code(), code) << status;
    EXPECT_THAT(status.message(), HasSubstr(message));
    EXPECT_EQ(target->parameters().values, before.values);
    EXPECT_EQ(target->parameters().version, before.version);
    EXPECT_EQ(target->counts(), counts);
  }
  void ExpectRefused(const std::string& path, absl::StatusCode code,
                     const std::string& message) {
    ExpectRefused(path, code, message, config_);
  }

  // `bytes` written as a file of its own.
  std::string Write(const std::string& name, const std::string& bytes) {
    const std::string path = TempPath(name);
    EXPECT_TRUE(WriteFileAtomically(path, bytes).ok());
    return path;
  }

  // The saved state, changed by `edit` and written again with a valid
  // checksum: contents a checksum cannot catch.
  template <typename Edit>
  std::string Edited(const std::string& name, Edit edit) {
    absl::StatusOr<proto::TrainingState> state = ReadTrainingState(path_);
    EXPECT_TRUE(state.ok()) << state.status();
    edit(*state);
    const std::string path = TempPath(name);
    EXPECT_TRUE(WriteTrainingState(path, *state).ok());
    return path;
  }

  ExperimentConfig config_ = SmallConfig(Schedule::kAsync);
  std::string path_ = TempPath("saved.state");
  std::unique_ptr<TrainingSchedule> saved_;
  std::string bytes_;
};

TEST_F(TrainingStateRefusalTest, RefusesAMissingFile) {
  ExpectRefused(TempPath("nowhere.state"), absl::StatusCode::kNotFound,
                "nowhere.state");
}

TEST_F(TrainingStateRefusalTest, RefusesTruncatedFiles) {
  for (size_t length : {size_t{0}, size_t{3}, size_t{20}, bytes_.size() / 2,
                        bytes_.size() - 1}) {
    SCOPED_TRACE(length);
    ExpectRefused(Write("torn.state", bytes_.substr(0, length)),
                  absl::StatusCode::kDataLoss, "truncated");
  }
}

TEST_F(TrainingStateRefusalTest, RefusesACorruptFile) {
  std::string corrupt = bytes_;
  corrupt[corrupt.size() * 2 / 3] ^= 0x10;
  ExpectRefused(Write("corrupt.state", corrupt), absl::StatusCode::kDataLoss,
                "checksum");
}

TEST_F(TrainingStateRefusalTest, RefusesOtherFormatsAndOtherFiles) {
  proto::TrainingStateFile file;
  ASSERT_TRUE(file.ParseFromString(bytes_));
  file.set_format(static_cast<proto::TrainingStateFormat>(2));
  ExpectRefused(Write("future.state", file.SerializeAsString()),
                absl::StatusCode::kDataLoss, "format version 2");
  const std::string network = TempPath("net.ckpt");
  ASSERT_TRUE(saved_->SaveCheckpoint(network).ok());
  ExpectRefused(network, absl::StatusCode::kDataLoss,
                "not a Ponder training state");
}

TEST_F(TrainingStateRefusalTest, RefusesAnotherConfigurationNamingIt) {
  ExperimentConfig other = config_;
  other.replay_capacity = 40;
  ExpectRefused(path_, absl::StatusCode::kInvalidArgument, "replay_capacity",
                other);
  other = config_;
  other.batch_size = 8;
  ExpectRefused(path_, absl::StatusCode::kInvalidArgument, "batch_size", other);
  other = config_;
  other.schedule = Schedule::kSync;
  ExpectRefused(path_, absl::StatusCode::kInvalidArgument, "schedule", other);
  NetworkOptions wider = kShape;
  wider.hidden_units = 16;
  ExpectRefused(path_, absl::StatusCode::kInvalidArgument, "shape", config_,
                wider);
}

TEST_F(TrainingStateRefusalTest, RefusesInconsistentContents) {
  ExpectRefused(Edited("composition.state",
                       [](proto::TrainingState& state) {
                         state.mutable_replay_episodes(0)->set_samples(1000);
                       }),
                absl::StatusCode::kDataLoss, "replay composition");
  ExpectRefused(Edited("samples.state",
                       [](proto::TrainingState& state) {
                         state.mutable_replay()->add_values(0.5f);
                       }),
                absl::StatusCode::kDataLoss, "replay buffer");
  ExpectRefused(Edited("weights.state",
                       [](proto::TrainingState& state) {
                         state.mutable_replay()->add_policy_weights(0.5f);
                       }),
                absl::StatusCode::kDataLoss, "policy weights");
  ExpectRefused(Edited("weight.state",
                       [](proto::TrainingState& state) {
                         state.mutable_replay()->set_value_weights(0, 2.0f);
                       }),
                absl::StatusCode::kDataLoss, "loss weight outside [0, 1]");
  ExpectRefused(Edited("rng.state",
                       [](proto::TrainingState& state) {
                         state.set_replay_rng("not a generator");
                       }),
                absl::StatusCode::kDataLoss, "RNG");
}

// A block of unweighted samples has no weights (a fixed run's state file is
// what it was before weights existed); the first weighted sample fills in
// the ones before it, and the weights come back exactly.
TEST(SampleBlockTest, LossWeightsRoundTripAndUnweightedBlocksCarryNone) {
  const std::vector<Sample> samples = RandomSamples(kShape, 4, 3);
  proto::SampleBlock unweighted;
  for (const Sample& sample : samples) AppendSample(sample, &unweighted);
  EXPECT_EQ(unweighted.policy_weights_size(), 0);
  EXPECT_EQ(unweighted.value_weights_size(), 0);

  std::vector<Sample> weighted = samples;
  weighted[2].policy_weight = 0.0f;
  weighted[2].value_weight = 0.75f;
  weighted[3].value_weight = 0.125f;
  proto::SampleBlock block;
  for (const Sample& sample : weighted) AppendSample(sample, &block);
  proto::SampleBlock parsed;
  ASSERT_TRUE(parsed.ParseFromString(block.SerializeAsString()));
  absl::StatusOr<std::vector<Sample>> back = SamplesFromBlock(
      parsed, kShape.observation_size, kShape.num_actions, "the block");
  ASSERT_TRUE(back.ok()) << back.status();
  ASSERT_EQ(back->size(), weighted.size());
  for (size_t i = 0; i < weighted.size(); ++i) {
    EXPECT_EQ((*back)[i].policy_weight, weighted[i].policy_weight) << i;
    EXPECT_EQ((*back)[i].value_weight, weighted[i].value_weight) << i;
    EXPECT_EQ((*back)[i].policy, weighted[i].policy) << i;
  }
}

}  // namespace
}  // namespace ponder
