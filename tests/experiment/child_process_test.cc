#include "experiment/child_process.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "common/file_util.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

std::string TempLog(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/child_process_test";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::filesystem::remove(path);
  return path;
}

TEST(ChildProcessTest, ReportsExitCodeAndLogsBothStreams) {
  const std::string log = TempLog("exit.log");
  absl::StatusOr<ChildProcess> child = ChildProcess::Spawn(
      {.argv = {"/bin/sh", "-c", "echo to-stdout; echo to-stderr >&2; exit 3"},
       .log_path = log,
       .name = "test"});
  ASSERT_TRUE(child.ok()) << child.status();
  EXPECT_EQ(child->WaitFor(30.0), 3);
  absl::StatusOr<std::string> text = ReadFile(log);
  ASSERT_TRUE(text.ok());
  EXPECT_THAT(*text, HasSubstr("to-stdout"));
  EXPECT_THAT(*text, HasSubstr("to-stderr"));
}

TEST(ChildProcessTest, StopEndsARunningChild) {
  absl::StatusOr<ChildProcess> child =
      ChildProcess::Spawn({.argv = {"/bin/sleep", "100"},
                           .log_path = TempLog("sleep.log"),
                           .name = "test"});
  ASSERT_TRUE(child.ok()) << child.status();
  EXPECT_FALSE(child->Poll().has_value());
  EXPECT_EQ(child->Stop(5.0), 128 + SIGTERM);
  EXPECT_EQ(child->Poll(), 128 + SIGTERM);
}

TEST(ChildProcessTest, ChildIgnoringTermIsKilledAfterGrace) {
  absl::StatusOr<ChildProcess> child = ChildProcess::Spawn(
      {.argv = {"/bin/sh", "-c", "trap '' TERM; echo ready; sleep 100"},
       .log_path = TempLog("trap.log"),
       .name = "test"});
  ASSERT_TRUE(child.ok()) << child.status();
  // Give the shell time to install its trap, by waiting for its output.
  for (int i = 0; i < 500 && TailOfFile(child->log_path(), 1) != "ready"; ++i) {
    child->WaitFor(0.01);
  }
  EXPECT_EQ(child->Stop(0.2), 128 + SIGKILL);
}

TEST(ChildProcessTest, MissingProgramIsAnErrorNamingIt) {
  absl::StatusOr<ChildProcess> child =
      ChildProcess::Spawn({.argv = {"/nonexistent/program"},
                           .log_path = TempLog("missing.log"),
                           .name = "ghost"});
  ASSERT_FALSE(child.ok());
  EXPECT_THAT(child.status().message(), HasSubstr("ghost"));
}

TEST(ChildProcessTest, UnwritableLogIsAnError) {
  absl::StatusOr<ChildProcess> child =
      ChildProcess::Spawn({.argv = {"/bin/true"},
                           .log_path = "/nonexistent/dir/x.log",
                           .name = "test"});
  ASSERT_FALSE(child.ok());
  EXPECT_THAT(child.status().message(), HasSubstr("/nonexistent/dir/x.log"));
}

// A parent killed with SIGKILL cannot stop its children; the kernel sends
// them SIGTERM, which a learner answers by writing its report.
TEST(ChildProcessTest, ChildGetsSigtermWhenItsParentIsKilled) {
  const std::string log = TempLog("orphan.log");
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  const pid_t parent = fork();
  ASSERT_GE(parent, 0);
  if (parent == 0) {
    // The parent to be killed: starts the child, says its pid, waits.
    absl::StatusOr<ChildProcess> child = ChildProcess::Spawn(
        {.argv = {"/bin/sh", "-c",
                  "trap 'echo got-term; exit 0' TERM; echo ready; "
                  "while :; do sleep 0.1; done"},
         .log_path = log,
         .name = "orphan"});
    const pid_t pid = child.ok() ? child->pid() : -1;
    if (write(pipe_fds[1], &pid, sizeof(pid)) != sizeof(pid)) _exit(1);
    while (true) pause();
  }
  close(pipe_fds[1]);
  pid_t orphan = -1;
  ASSERT_EQ(read(pipe_fds[0], &orphan, sizeof(orphan)),
            static_cast<ssize_t>(sizeof(orphan)));
  close(pipe_fds[0]);
  ASSERT_GT(orphan, 0);
  // Kill the parent once the child's trap is in place.
  for (int i = 0; i < 6000 && TailOfFile(log, 1) != "ready"; ++i) {
    usleep(10000);
  }
  kill(parent, SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(parent, &status, 0), parent);
  // The orphan is no child of this process: watch its log instead.
  for (int i = 0; i < 6000 && TailOfFile(log, 1) != "got-term"; ++i) {
    usleep(10000);
  }
  const bool signalled = TailOfFile(log, 1) == "got-term";
  if (!signalled) kill(orphan, SIGKILL);
  EXPECT_TRUE(signalled) << TailOfFile(log, 5);
}

TEST(TailOfFileTest, KeepsTheLastLines) {
  const std::string log = TempLog("tail.log");
  absl::StatusOr<ChildProcess> child = ChildProcess::Spawn(
      {.argv = {"/bin/sh", "-c", "for i in 1 2 3 4 5; do echo line$i; done"},
       .log_path = log,
       .name = "test"});
  ASSERT_TRUE(child.ok());
  child->WaitFor(30.0);
  EXPECT_EQ(TailOfFile(log, 2), "line4\nline5");
  EXPECT_THAT(TailOfFile(TempLog("absent.log"), 2), HasSubstr("no log"));
}

}  // namespace
}  // namespace ponder
