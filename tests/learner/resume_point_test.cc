#include "learner/resume_point.h"

#include <filesystem>
#include <fstream>
#include <string>

#include "common/file_util.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

std::string TempPath(const std::string& name) {
  const std::string dir = testing::TempDir() + "/resume_point_test";
  std::filesystem::create_directories(dir);
  return dir + "/" + name;
}

TEST(ResumePointTest, WritesAndReadsBackEveryField) {
  proto::SessionState state;
  state.set_number(3);
  state.set_weights_version(41);
  state.set_budget_used_s(12.5);
  state.set_episode_rows(40);
  state.add_slots()->mutable_resume_point()->set_next_episode(17);
  state.mutable_statistics()->add_finished_return(21.0);
  const std::string path = TempPath("good.pb");
  ASSERT_TRUE(WriteResumePoint(path, state).ok());
  absl::StatusOr<proto::SessionState> read = ReadResumePoint(path);
  ASSERT_TRUE(read.ok()) << read.status();
  EXPECT_EQ(read->SerializeAsString(), state.SerializeAsString());
}

TEST(ResumePointTest, NoFileIsNotFound) {
  absl::StatusOr<proto::SessionState> read =
      ReadResumePoint(TempPath("missing.pb"));
  EXPECT_TRUE(absl::IsNotFound(read.status()));
}

TEST(ResumePointTest, DamagedFilesAreRefusedNamingThePath) {
  proto::SessionState state;
  state.set_weights_version(41);
  const std::string path = TempPath("damaged.pb");
  ASSERT_TRUE(WriteResumePoint(path, state).ok());
  absl::StatusOr<std::string> bytes = ReadFile(path);
  ASSERT_TRUE(bytes.ok());
  for (size_t cut : {bytes->size() - 1, bytes->size() / 2, size_t{0}}) {
    std::string torn = bytes->substr(0, cut);
    ASSERT_TRUE(WriteFileAtomically(path, torn).ok());
    EXPECT_FALSE(ReadResumePoint(path).ok()) << cut;
  }
  std::string flipped = *bytes;
  flipped[flipped.size() / 2] ^= 0x10;
  ASSERT_TRUE(WriteFileAtomically(path, flipped).ok());
  absl::StatusOr<proto::SessionState> read = ReadResumePoint(path);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find(path), std::string::npos);
}

}  // namespace
}  // namespace ponder
