#include "net/checkpoint.h"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "common/checksum.h"
#include "common/file_util.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "net/trainer.h"
#include "tests/net/test_util.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

constexpr NetworkOptions kShape{.observation_size = 4,
                                .num_actions = 2,
                                .hidden_units = 8,
                                .hidden_layers = 2};

void Train(Trainer& trainer, int first_batch, int steps,
           const NetworkOptions& shape = kShape) {
  for (int step = first_batch; step < first_batch + steps; ++step) {
    const std::vector<Sample> samples = RandomSamples(shape, 16, step);
    ASSERT_TRUE(trainer.Update(Pointers(samples)).ok());
  }
}

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "/" + name;
}

class CheckpointTest : public ::testing::Test {
 protected:
  // A trained network saved to path_; the trainer keeps going from there.
  void SetUp() override {
    path_ = TempPath("net.ckpt");
    Train(trainer_, 0, 5);
    ASSERT_TRUE(trainer_.SaveCheckpoint(path_).ok());
  }

  // A fresh network and trainer whose load attempt on `path` must fail
  // without changing them.
  void ExpectRejected(const std::string& path, absl::StatusCode code,
                      const std::string& message,
                      const NetworkOptions& shape = kShape) {
    PolicyValueNetwork network = MakeNetwork(shape, 99);
    Trainer trainer(TrainerOptions(), &network);
    Train(trainer, 100, 1, shape);
    const Parameters before = network.parameters();
    const absl::Status status = trainer.LoadCheckpoint(path);
    EXPECT_EQ(status.code(), code) << status;
    EXPECT_THAT(status.message(), HasSubstr(message));
    EXPECT_EQ(network.parameters().values, before.values);
    EXPECT_EQ(network.parameters().version, before.version);
    EXPECT_EQ(trainer.steps(), 1);
  }

  std::string path_;
  PolicyValueNetwork network_ = MakeNetwork(kShape, 1);
  Trainer trainer_{TrainerOptions(), &network_};
};

TEST_F(CheckpointTest, RoundTripContinuesTheSameTrajectory) {
  PolicyValueNetwork restored = MakeNetwork(kShape, 2);  // other weights
  Trainer restored_trainer(TrainerOptions(), &restored);
  ASSERT_TRUE(restored_trainer.LoadCheckpoint(path_).ok());
  EXPECT_EQ(restored.parameters().values, network_.parameters().values);
  EXPECT_EQ(restored.parameters().version, 5u);
  EXPECT_EQ(restored_trainer.steps(), 5);

  // Adam's moments and step count came along: the next steps agree bit for
  // bit with the trainer that never stopped.
  Train(trainer_, 5, 5);
  Train(restored_trainer, 5, 5);
  EXPECT_EQ(restored.parameters().values, network_.parameters().values);
  EXPECT_EQ(restored.parameters().version, network_.parameters().version);
}

TEST_F(CheckpointTest, ReadBackHoldsEverything) {
  absl::StatusOr<Checkpoint> checkpoint = ReadCheckpoint(path_);
  ASSERT_TRUE(checkpoint.ok()) << checkpoint.status();
  EXPECT_EQ(checkpoint->shape, kShape);
  EXPECT_EQ(checkpoint->parameters.values, network_.parameters().values);
  EXPECT_EQ(checkpoint->adam_step, 5);
  EXPECT_EQ(checkpoint->adam_m.size(), network_.parameter_count());
  EXPECT_EQ(checkpoint->adam_v.size(), network_.parameter_count());
}

TEST_F(CheckpointTest, WrongShapeIsRejected) {
  NetworkOptions other = kShape;
  other.num_actions = 3;
  ExpectRejected(path_, absl::StatusCode::kInvalidArgument, "4-8x2-2", other);
}

TEST_F(CheckpointTest, CorruptTruncatedAndForeignFilesAreRejected) {
  absl::StatusOr<std::string> bytes = ReadFile(path_);
  ASSERT_TRUE(bytes.ok());

  std::string corrupt = *bytes;
  corrupt[corrupt.size() / 2] ^= 0x10;
  ASSERT_TRUE(WriteFileAtomically(TempPath("corrupt.ckpt"), corrupt).ok());
  ExpectRejected(TempPath("corrupt.ckpt"), absl::StatusCode::kDataLoss,
                 "checksum");

  // Two parameters change sign: the word-wise FNV-1a of format 1 missed
  // this when both sat at odd positions.
  std::string flipped = *bytes;
  constexpr size_t kFirstParameter = 8 + 4 + 4 * 4 + 8 + 8 + 8;
  for (size_t index : {1, 7}) {
    flipped[kFirstParameter + 4 * index + 3] ^= static_cast<char>(0x80);
  }
  ASSERT_TRUE(WriteFileAtomically(TempPath("flipped.ckpt"), flipped).ok());
  ExpectRejected(TempPath("flipped.ckpt"), absl::StatusCode::kDataLoss,
                 "checksum");

  for (size_t length : {bytes->size() - 1, size_t{20}}) {
    ASSERT_TRUE(
        WriteFileAtomically(TempPath("short.ckpt"), bytes->substr(0, length))
            .ok());
    ExpectRejected(TempPath("short.ckpt"), absl::StatusCode::kDataLoss,
                   "truncated");
  }

  std::string foreign = *bytes;
  foreign[0] = 'X';
  ASSERT_TRUE(WriteFileAtomically(TempPath("foreign.ckpt"), foreign).ok());
  ExpectRejected(TempPath("foreign.ckpt"), absl::StatusCode::kDataLoss,
                 "magic");

  // A file of format 1 (before the checksum was XXH3) says what it is.
  std::string old = *bytes;
  old[8] = 1;
  ASSERT_TRUE(WriteFileAtomically(TempPath("old.ckpt"), old).ok());
  ExpectRejected(TempPath("old.ckpt"), absl::StatusCode::kDataLoss,
                 "format version 1, this build reads only version 2");
  ExpectRejected(TempPath("old.ckpt"), absl::StatusCode::kDataLoss,
                 "older Ponder");

  ExpectRejected(TempPath("missing.ckpt"), absl::StatusCode::kNotFound, "");
}

// The checksum guards against accidents, not against a crafted file: a
// header claiming a billion hidden layers, with its checksum made to match,
// is refused at once instead of laying out a billion layers (found by
// fuzz/checkpoint_fuzzer.cc).
TEST_F(CheckpointTest, AHeaderWithAbsurdlyManyLayersIsRefused) {
  absl::StatusOr<std::string> bytes = ReadFile(path_);
  ASSERT_TRUE(bytes.ok());
  std::string crafted = *bytes;
  constexpr size_t kHiddenLayers = 8 + 4 + 3 * 4;
  const int32_t layers = 1 << 30;
  std::memcpy(crafted.data() + kHiddenLayers, &layers, sizeof(layers));
  const size_t body = crafted.size() - sizeof(uint64_t);
  const uint64_t checksum = Checksum64(absl::string_view(crafted.data(), body));
  std::memcpy(crafted.data() + body, &checksum, sizeof(checksum));
  ASSERT_TRUE(WriteFileAtomically(TempPath("layers.ckpt"), crafted).ok());
  ExpectRejected(TempPath("layers.ckpt"), absl::StatusCode::kDataLoss,
                 "inconsistent shape header");
}

}  // namespace
}  // namespace ponder
