// LaunchRun's start and failure paths: actors connect where the learner says
// it listens; a failed actor is reported with its log and restarted if
// asked, and the run goes on; when the learner fails, never says where it
// listens, or every actor has failed, the others are stopped and the error
// names the cause. The children
// here are a shell script standing in for `ponder learner` and `ponder
// actor`, so that the failure is certain.
#include "experiment/run_launcher.h"

#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/file_util.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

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

// What LaunchRun shows goes to a file, which a fake learner can watch.
class DisplayFile {
 public:
  explicit DisplayFile(const std::string& path)
      : path_(path), file_(std::fopen(path.c_str(), "w")) {
    std::setvbuf(file_, nullptr, _IONBF, 0);
  }
  ~DisplayFile() { std::fclose(file_); }
  FILE* get() const { return file_; }
  const std::string& path() const { return path_; }
  std::string Text() const { return ReadFile(path_).value_or(""); }

 private:
  std::string path_;
  FILE* file_;
};

// A learner that publishes its endpoint and exits 0 once the launcher's
// display (at $DISPLAY_FILE, in the script) says `line`.
std::string LearnerUntilDisplaySays(const std::string& display,
                                    const std::string& line) {
  return absl::StrCat(kPublishEndpoint,
                      "if [ \"$1\" = learner ]; then\n"
                      "  until grep -q '",
                      line, "' '", display,
                      "'; do sleep 0.05; done\n"
                      "  exit 0\n"
                      "fi\n");
}

std::string FreshTestDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Two actors, of which actor-1 runs `actor_one` (shell) and fails; the
// learner ends once the display says actor-1 is given up.
RunLaunchOptions ActorOneFails(const std::string& dir,
                               const DisplayFile& display,
                               const std::string& actor_one) {
  RunLaunchOptions options;
  options.binary = WriteScript(
      dir, LearnerUntilDisplaySays(display.path(), "goes on without") +
               "case \"$3\" in --actor_name=actor-1)\n  " + actor_one +
               "; exit 3;;\n"
               "esac\n"
               "exec sleep 100\n");
  options.out_dir = dir + "/run";
  options.config.actors = 2;
  options.display = display.get();
  options.poll_every_s = 0.01;
  options.actor_exit_grace_s = 0.1;
  return options;
}

TEST(RunLauncherTest, AFailedActorIsReportedAndTheRunGoesOn) {
  const std::string dir = FreshTestDir("run_launcher_one_fails");
  DisplayFile display(dir + "/display.txt");
  absl::StatusOr<RunOutcome> outcome = LaunchRun(
      ActorOneFails(dir, display, "echo \"actor-1 says: lost my way\""));
  ASSERT_TRUE(outcome.ok()) << outcome.status() << display.Text();
  EXPECT_FALSE(outcome->interrupted);
  const std::string shown = display.Text();
  EXPECT_THAT(shown, HasSubstr("actor-1 exited with code 3"));
  EXPECT_THAT(shown, HasSubstr("actor-1 says: lost my way"));
  EXPECT_THAT(shown, HasSubstr("actor-1 is not restarted"));
  // actor-0 ran on until the learner ended, then was stopped.
  EXPECT_THAT(shown, HasSubstr("note: actor-0 exited with code 143"));
}

TEST(RunLauncherTest, AFailedActorIsRestartedInItsSlotWithItsArguments) {
  const std::string dir = FreshTestDir("run_launcher_restart");
  DisplayFile display(dir + "/display.txt");
  RunLaunchOptions options = ActorOneFails(dir, display, "echo \"started $*\"");
  options.restart_actors = 2;
  absl::StatusOr<RunOutcome> outcome = LaunchRun(options);
  ASSERT_TRUE(outcome.ok()) << outcome.status() << display.Text();
  const std::string shown = display.Text();
  EXPECT_THAT(shown, HasSubstr("restarting actor-1 (restart 1 of 2)"));
  EXPECT_THAT(shown, HasSubstr("restarting actor-1 (restart 2 of 2)"));
  absl::StatusOr<std::string> log = ReadFile(dir + "/run/logs/actor-1.log");
  ASSERT_TRUE(log.ok());
  const std::vector<std::string> starts =
      absl::StrSplit(*log, '\n', absl::SkipEmpty());
  ASSERT_EQ(starts.size(), 3u) << *log;
  EXPECT_THAT(starts[0], HasSubstr("--actor_name=actor-1"));
  EXPECT_EQ(starts[1], starts[0]);
  EXPECT_EQ(starts[2], starts[0]);
}

TEST(RunLauncherTest, EveryActorFailingStopsTheLearner) {
  const std::string dir = FreshTestDir("run_launcher_fail");
  DisplayFile display(dir + "/display.txt");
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
  options.display = display.get();
  absl::StatusOr<RunOutcome> outcome = LaunchRun(options);
  ASSERT_FALSE(outcome.ok());
  EXPECT_THAT(outcome.status().message(),
              HasSubstr("every one of the 2 actor(s) failed"));
  EXPECT_THAT(outcome.status().message(), HasSubstr("learner was stopped"));
  const std::string shown = display.Text();
  EXPECT_THAT(shown, HasSubstr("actor-0 exited with code 3"));
  EXPECT_THAT(shown, HasSubstr("actor-1 exited with code 3"));
  // The actor got the endpoint the learner published.
  EXPECT_THAT(shown, HasSubstr("cannot reach --connect=tcp://127.0.0.1:4321"));
  absl::StatusOr<std::string> learner_log =
      ReadFile(dir + "/run/logs/learner.log");
  ASSERT_TRUE(learner_log.ok());
  EXPECT_THAT(*learner_log,
              HasSubstr("learner asked to --bind=tcp://127.0.0.1:*"));
}

TEST(RunLauncherTest, ResumeAsksTheLearnerToContinueAndAppendsToTheLogs) {
  const std::string dir = FreshTestDir("run_launcher_resume");
  std::filesystem::create_directories(dir + "/run/logs");
  ASSERT_TRUE(
      WriteFileAtomically(dir + "/run/logs/learner.log", "first part\n").ok());
  RunLaunchOptions options;
  options.binary = WriteScript(dir, std::string(kPublishEndpoint) +
                                        "echo \"args: $*\"\n"
                                        "[ \"$1\" = learner ] && exit 0\n"
                                        "exec sleep 100\n");
  options.out_dir = dir + "/run";
  options.display = nullptr;
  options.actor_exit_grace_s = 0.1;
  options.resume = true;
  absl::StatusOr<RunOutcome> outcome = LaunchRun(options);
  ASSERT_TRUE(outcome.ok()) << outcome.status();
  absl::StatusOr<std::string> log = ReadFile(dir + "/run/logs/learner.log");
  ASSERT_TRUE(log.ok());
  EXPECT_THAT(*log, StartsWith("first part\n"));
  EXPECT_THAT(*log, HasSubstr(absl::StrCat("--out=", dir, "/run --resume")));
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
