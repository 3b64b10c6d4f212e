#include "common/file_util.h"

#include <sys/stat.h>
#include <unistd.h>

#include <string>

#include "absl/strings/str_cat.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

std::string TempPath(const std::string& name) {
  return absl::StrCat(testing::TempDir(), "/file_util_", getpid(), "_", name);
}

TEST(FileUtilTest, WriteThenReadGivesTheSameBytes) {
  const std::string path = TempPath("bytes");
  std::string contents = "line one\n";
  contents.push_back('\0');
  contents += std::string(200000, 'x');  // more than one read buffer
  ASSERT_TRUE(WriteFileAtomically(path, contents).ok());
  absl::StatusOr<std::string> read = ReadFile(path);
  ASSERT_TRUE(read.ok()) << read.status();
  EXPECT_EQ(*read, contents);
  // Replacing leaves no temporary file behind.
  ASSERT_TRUE(WriteFileAtomically(path, "short").ok());
  EXPECT_EQ(ReadFile(path).value_or(""), "short");
  struct stat info;
  EXPECT_NE(stat((path + ".tmp").c_str(), &info), 0);
  unlink(path.c_str());
}

TEST(FileUtilTest, MissingFileIsNotFoundNamingThePath) {
  const std::string path = TempPath("missing");
  absl::StatusOr<std::string> read = ReadFile(path);
  EXPECT_EQ(read.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(read.status().message(), HasSubstr(path));
}

TEST(FileUtilTest, UnwritableFolderIsAnErrorNamingThePath) {
  const std::string path = TempPath("no_such_dir") + "/file.json";
  absl::Status status = WriteFileAtomically(path, "{}");
  EXPECT_FALSE(status.ok());
  EXPECT_THAT(status.message(), HasSubstr("no_such_dir"));
}

TEST(FileUtilTest, LinksAtEitherNameAreReplacedNeverFollowed) {
  const std::string path = TempPath("linked");
  const std::string victim = TempPath("victim");
  ASSERT_TRUE(WriteFileAtomically(victim, "the victim's\n").ok());
  for (const std::string& link : {path + ".tmp", path}) {
    ASSERT_EQ(symlink(victim.c_str(), link.c_str()), 0);
  }
  ASSERT_TRUE(WriteFileAtomically(path, "mine\n").ok());
  EXPECT_EQ(ReadFile(victim).value_or(""), "the victim's\n");
  EXPECT_EQ(ReadFile(path).value_or(""), "mine\n");
  struct stat info;
  ASSERT_EQ(lstat(path.c_str(), &info), 0);
  EXPECT_TRUE(S_ISREG(info.st_mode));
  EXPECT_NE(lstat((path + ".tmp").c_str(), &info), 0);
}

}  // namespace
}  // namespace ponder
