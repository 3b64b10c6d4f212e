// LaunchRun's start and failure paths: actors connect where the learner says
// it listens; when a child fails, or the learner never says, the others are
// stopped and the error names the child and quotes its log. The children
// here are a shell script standing in for `ponder learner` and `ponder
// actor`, so that the failure is certain.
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

// The learner's arguments are learner --bind=... --out=DIR, then the
// experiment's flags.
constexpr char kPublishEndpoint[] =
    "if [ \"$1\" = learner ]; then\n"
    "  echo \"learner asked to $2\"\n"
    "  echo tcp://127.0.0.1:4321 > \"${3#--out=}/endpoint\"\n"
    "fi\n";

TEST(RunLauncherTest, FailedActorStopsTheRunAndReportsItsLog) {
  const std::string dir = ::testing::TempDir() + "/run_launcher_fail";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  RunLaunchOptions options;
  options.binary =
      WriteScript(dir, std::string(kPublishEndpoint) +
                           "if [ \"$1\" = actor ]; then\n"
                           "  echo \"actor says: cannot reach $2\"\n"
                           "  exit 3\n"
                           "fi\n"
                           "exec sleep 100\n");
  options.out_dir = dir + "/run";
  options.config.actors = 2;
  options.display = nullptr;
  absl::StatusOr<RunOutcome> outcome = LaunchRun(options);
  ASSERT_FALSE(outcome.ok());
  EXPECT_THAT(outcome.status().message(), HasSubstr("actor-"));
  EXPECT_THAT(outcome.status().message(), HasSubstr("code 3"));
  // The actor got the endpoint the learner published.
  EXPECT_THAT(outcome.status().message(),
              HasSubstr("cannot reach --connect=tcp://127.0.0.1:4321"));
  absl::StatusOr<std::string> learner_log =
      ReadFile(dir + "/run/logs/learner.log");
  ASSERT_TRUE(learner_log.ok());
  EXPECT_THAT(*learner_log,
              HasSubstr("learner asked to --bind=tcp://127.0.0.1:*"));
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

TEST(RunLauncherTest, LearnerThatPublishesNoEndpointIsStopped) {
  const std::string dir = ::testing::TempDir() + "/run_launcher_silent";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir + "/run");
  // A previous learner's endpoint is not taken for this one's.
  ASSERT_TRUE(
      WriteFileAtomically(dir + "/run/endpoint", "tcp://127.0.0.1:1\n").ok());
  RunLaunchOptions options;
  options.binary = WriteScript(dir,
                               "if [ \"$1\" = actor ]; then exit 3; fi\n"
                               "echo 'learner: still loading' >&2\n"
                               "exec sleep 100\n");
  options.out_dir = dir + "/run";
  options.display = nullptr;
  options.endpoint_timeout_s = 0.5;
  options.learner_report_grace_s = 1.0;
  absl::StatusOr<RunOutcome> outcome = LaunchRun(options);
  ASSERT_FALSE(outcome.ok());
  EXPECT_EQ(outcome.status().code(), absl::StatusCode::kDeadlineExceeded);
  EXPECT_THAT(outcome.status().message(), HasSubstr("wrote no endpoint"));
  EXPECT_THAT(outcome.status().message(), HasSubstr("still loading"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/run/logs/actor-0.log"));
}

}  // namespace
}  // namespace ponder
