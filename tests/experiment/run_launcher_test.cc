// LaunchRun's failure path: when a child fails, the others are stopped and
// the error names the child and quotes its log. The children here are a
// shell script standing in for `ponder learner` and `ponder actor`, so that
// the failure is certain.
#include "experiment/run_launcher.h"

#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "common/file_util.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

std::string WriteScript(const std::string& dir, const std::string& body) {
  const std::string path = dir + "/fake_ponder.sh";
  EXPECT_TRUE(WriteFileAtomically(path, "#!/bin/sh\n" + body).ok());
  chmod(path.c_str(), 0755);
  return path;
}

TEST(RunLauncherTest, FailedActorStopsTheRunAndReportsItsLog) {
  const std::string dir = ::testing::TempDir() + "/run_launcher_fail";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  RunLaunchOptions options;
  options.binary = WriteScript(dir,
                               "if [ \"$1\" = actor ]; then\n"
                               "  echo \"actor says: cannot reach $2\"\n"
                               "  exit 3\n"
                               "fi\n"
                               "exec sleep 100\n");
  options.out_dir = dir + "/run";
  options.actors = 2;
  options.display = nullptr;
  absl::StatusOr<RunOutcome> outcome = LaunchRun(options);
  ASSERT_FALSE(outcome.ok());
  EXPECT_THAT(outcome.status().message(), HasSubstr("actor-"));
  EXPECT_THAT(outcome.status().message(), HasSubstr("code 3"));
  EXPECT_THAT(outcome.status().message(),
              HasSubstr("cannot reach --connect=tcp://127.0.0.1:"));
}

TEST(RunLauncherTest, FailedLearnerIsReported) {
  const std::string dir = ::testing::TempDir() + "/run_launcher_learner";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  RunLaunchOptions options;
  options.binary = WriteScript(dir,
                               "if [ \"$1\" = learner ]; then\n"
                               "  echo 'learner: address in use' >&2\n"
                               "  exit 1\n"
                               "fi\n"
                               "exec sleep 100\n");
  options.out_dir = dir + "/run";
  options.display = nullptr;
  absl::StatusOr<RunOutcome> outcome = LaunchRun(options);
  ASSERT_FALSE(outcome.ok());
  EXPECT_THAT(outcome.status().message(), HasSubstr("learner exited"));
  EXPECT_THAT(outcome.status().message(), HasSubstr("address in use"));
}

}  // namespace
}  // namespace ponder
