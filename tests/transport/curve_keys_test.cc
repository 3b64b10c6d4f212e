// Key pairs and key files: what keygen writes reads back, file modes, and
// clear refusals of missing, malformed and exposed key files.
#include "transport/curve_keys.h"

#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "absl/strings/str_format.h"
#include "common/file_util.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

std::string FreshDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/curve_keys/" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

mode_t Mode(const std::string& path) {
  struct stat info;
  EXPECT_EQ(::stat(path.c_str(), &info), 0) << path;
  return info.st_mode & 0777;
}

TEST(CurveKeysTest, WrittenPairReadsBack) {
  const std::string dir = FreshDir("pair") + "/made/here";
  absl::StatusOr<CurveKeyPair> pair = GenerateCurveKeyPair();
  ASSERT_TRUE(pair.ok()) << pair.status();
  EXPECT_TRUE(IsCurveKey(pair->public_key));
  EXPECT_NE(pair->public_key, pair->secret_key);
  ASSERT_TRUE(WriteCurveKeyPair(*pair, dir, "actor").ok());
  EXPECT_EQ(Mode(dir + "/actor.key"), 0600);
  EXPECT_EQ(Mode(dir + "/actor.pub"), 0644);

  absl::StatusOr<CurveKeyPair> read = ReadCurveSecretKey(dir + "/actor.key");
  ASSERT_TRUE(read.ok()) << read.status();
  EXPECT_EQ(read->secret_key, pair->secret_key);
  // The public key is derived from the secret one.
  EXPECT_EQ(read->public_key, pair->public_key);
  absl::StatusOr<std::string> public_key =
      ReadCurvePublicKey(dir + "/actor.pub");
  ASSERT_TRUE(public_key.ok()) << public_key.status();
  EXPECT_EQ(*public_key, pair->public_key);
}

TEST(CurveKeysTest, NeverReplacesAKey) {
  const std::string dir = FreshDir("replace");
  CurveKeyPair first = *GenerateCurveKeyPair();
  ASSERT_TRUE(WriteCurveKeyPair(first, dir, "learner").ok());
  absl::Status again =
      WriteCurveKeyPair(*GenerateCurveKeyPair(), dir, "learner");
  EXPECT_TRUE(absl::IsAlreadyExists(again)) << again;
  EXPECT_NE(again.message().find("learner.key exists"), std::string::npos)
      << again;
  EXPECT_EQ(ReadCurveSecretKey(dir + "/learner.key")->secret_key,
            first.secret_key);
  // A lone .pub blocks the pair too, before anything is written.
  ASSERT_TRUE(WriteFileAtomically(dir + "/probe.pub", "x").ok());
  EXPECT_TRUE(absl::IsAlreadyExists(
      WriteCurveKeyPair(*GenerateCurveKeyPair(), dir, "probe")));
  EXPECT_FALSE(std::filesystem::exists(dir + "/probe.key"));
}

TEST(CurveKeysTest, RefusesAnExposedSecretKey) {
  const std::string dir = FreshDir("exposed");
  ASSERT_TRUE(WriteCurveKeyPair(*GenerateCurveKeyPair(), dir, "learner").ok());
  ASSERT_EQ(::chmod((dir + "/learner.key").c_str(), 0644), 0);
  absl::StatusOr<CurveKeyPair> read = ReadCurveSecretKey(dir + "/learner.key");
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find("readable by other users"),
            std::string::npos)
      << read.status();
  EXPECT_NE(read.status().message().find("chmod 600 " + dir + "/learner.key"),
            std::string::npos)
      << read.status();
  // Group-readable is how a Kubernetes Secret with fsGroup arrives.
  ASSERT_EQ(::chmod((dir + "/learner.key").c_str(), 0440), 0);
  EXPECT_TRUE(ReadCurveSecretKey(dir + "/learner.key").ok());
  // Nothing more: not writable by the group, nor any access for others.
  for (mode_t mode : {0660, 0604, 0601}) {
    ASSERT_EQ(::chmod((dir + "/learner.key").c_str(), mode), 0);
    absl::StatusOr<CurveKeyPair> loose =
        ReadCurveSecretKey(dir + "/learner.key");
    ASSERT_FALSE(loose.ok()) << std::oct << mode;
    EXPECT_NE(loose.status().message().find(absl::StrFormat("mode %04o", mode)),
              std::string::npos)
        << loose.status();
  }
}

TEST(CurveKeysTest, AuthorizedKeysOthersCouldWriteAreRefused) {
  const std::string dir = FreshDir("writable") + "/clients";
  ASSERT_TRUE(WriteCurveKeyPair(*GenerateCurveKeyPair(), dir, "actor").ok());
  ASSERT_EQ(::chmod(dir.c_str(), 0755), 0);
  EXPECT_TRUE(ReadAuthorizedKeys(dir).ok());
  struct Case {
    std::string path;
    mode_t mode;
  };
  for (const Case& c :
       {Case{dir, 0777}, Case{dir, 0775}, Case{dir + "/actor.pub", 0666}}) {
    ASSERT_EQ(::chmod(c.path.c_str(), c.mode), 0);
    absl::StatusOr<std::vector<std::string>> keys = ReadAuthorizedKeys(dir);
    ASSERT_FALSE(keys.ok()) << c.path;
    EXPECT_NE(keys.status().message().find(
                  absl::StrFormat("%s has mode %04o", c.path, c.mode)),
              std::string::npos)
        << keys.status();
    ASSERT_EQ(::chmod(c.path.c_str(), c.path == dir ? 0755 : 0644), 0);
  }
}

TEST(CurveKeysTest, MissingAndMalformedFilesAreNamed) {
  const std::string dir = FreshDir("malformed");
  absl::StatusOr<std::string> missing = ReadCurvePublicKey(dir + "/none.pub");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find(dir + "/none.pub"),
            std::string::npos)
      << missing.status();
  EXPECT_NE(missing.status().message().find("ponder keygen"),
            std::string::npos);

  for (const char* text :
       {"", "short", "0123456789012345678901234567890123456789X",
        "~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~"}) {
    ASSERT_TRUE(WriteFileAtomically(dir + "/bad.pub", text).ok());
    absl::StatusOr<std::string> bad = ReadCurvePublicKey(dir + "/bad.pub");
    ASSERT_FALSE(bad.ok()) << "accepted '" << text << "'";
    EXPECT_TRUE(absl::IsInvalidArgument(bad.status())) << bad.status();
    EXPECT_NE(bad.status().message().find(dir + "/bad.pub"), std::string::npos)
        << bad.status();
  }
  ASSERT_TRUE(WriteFileAtomically(dir + "/bad.key", "not a key\n").ok());
  ASSERT_EQ(::chmod((dir + "/bad.key").c_str(), 0600), 0);
  absl::StatusOr<CurveKeyPair> bad_secret =
      ReadCurveSecretKey(dir + "/bad.key");
  ASSERT_FALSE(bad_secret.ok());
  EXPECT_NE(bad_secret.status().message().find("secret key file"),
            std::string::npos)
      << bad_secret.status();
}

TEST(CurveKeysTest, AuthorizedKeysAreThePubFilesOfADirectory) {
  const std::string dir = FreshDir("authorized");
  CurveKeyPair a = *GenerateCurveKeyPair();
  CurveKeyPair b = *GenerateCurveKeyPair();
  ASSERT_TRUE(WriteCurveKeyPair(a, dir, "a").ok());
  ASSERT_TRUE(WriteCurveKeyPair(b, dir, "b").ok());
  // Kubernetes mounts a Secret with hidden ..data entries; they are skipped,
  // as are files that are not *.pub.
  std::filesystem::create_directories(dir + "/..data");
  ASSERT_TRUE(WriteFileAtomically(dir + "/..data/x.pub", "junk").ok());
  ASSERT_TRUE(WriteFileAtomically(dir + "/README", "junk").ok());
  absl::StatusOr<std::vector<std::string>> keys = ReadAuthorizedKeys(dir);
  ASSERT_TRUE(keys.ok()) << keys.status();
  std::vector<std::string> expected = {a.public_key, b.public_key};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(*keys, expected);

  ASSERT_TRUE(WriteFileAtomically(dir + "/broken.pub", "junk").ok());
  absl::StatusOr<std::vector<std::string>> broken = ReadAuthorizedKeys(dir);
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.status().message().find("broken.pub"), std::string::npos)
      << broken.status();

  const std::string empty = FreshDir("authorized_empty");
  absl::StatusOr<std::vector<std::string>> none = ReadAuthorizedKeys(empty);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.status().message().find("no *.pub files"), std::string::npos)
      << none.status();
  EXPECT_FALSE(ReadAuthorizedKeys(empty + "/missing").ok());
}

}  // namespace
}  // namespace ponder
