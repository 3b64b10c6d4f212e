// A full disk pauses a run and never loses it, end to end with real
// processes on a small tmpfs (mounted here; skipped without root): rows that
// cannot be appended wait and are written once there is room; a disk that
// stays full stops the run cleanly, resumably, with the reason on the
// terminal and few log lines; a disk full from the start is named.
#include <fcntl.h>
#include <signal.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "common/file_util.h"
#include "experiment/child_process.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "rundir/records.h"
#include "rundir/run_directory.h"
#include "rundir/run_reader.h"
#include "tests/testing/ponder_process.h"
#include "tests/testing/processes.h"
#include "tests/testing/run_checks.h"

namespace ponder {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A tmpfs of `size` at a fresh folder, unmounted when destroyed.
class SmallDisk {
 public:
  SmallDisk(const std::string& name, const std::string& size)
      : dir_(FreshDir(name)), disk_(dir_ + "/disk") {
    fs::create_directories(disk_);
    const std::string options = "size=" + size;
    mounted_ =
        ::mount("tmpfs", disk_.c_str(), "tmpfs", 0, options.c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(disk_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  const std::string& dir() const { return dir_; }  // not on the disk
  const std::string& disk() const { return disk_; }

  // Fills what is left of the disk.
  void Fill() {
    const int fd = ::open((disk_ + "/filler").c_str(),
                          O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    ASSERT_GE(fd, 0);
    const std::string block(1 << 16, 'x');
    while (::write(fd, block.data(), block.size()) > 0) {
    }
    // The last pages a partial write left.
    while (::write(fd, block.data(), 1) > 0) {
    }
    EXPECT_EQ(errno, ENOSPC);
    ::close(fd);
  }
  void Free() { fs::remove(disk_ + "/filler"); }

 private:
  std::string dir_;
  std::string disk_;
  bool mounted_ = false;
};

#define SKIP_WITHOUT_DISK(disk)                                               \
  if (!(disk).mounted()) {                                                    \
    GTEST_SKIP() << "cannot mount a tmpfs (needs root): " << strerror(errno); \
  }

std::vector<std::string> Experiment(const std::string& checkpoint_every,
                                    const std::string& budget = "120s") {
  return {"--env=cartpole",
          "--n_mcts=4",
          "--seed=5",
          "--budget_kind=modeled",
          "--cost_profile=paper2019",
          "--budget=" + budget,
          "--checkpoint_every=" + checkpoint_every};
}

TEST(FullDiskTest, ADiskFullFromTheStartIsNamedOnTheTerminal) {
  SmallDisk disk("full_start", "256k");
  SKIP_WITHOUT_DISK(disk);
  disk.Fill();
  std::vector<std::string> args = {"run", "--out=" + disk.disk() + "/run"};
  for (const std::string& flag : Experiment("20s")) args.push_back(flag);
  PonderResult result = RunPonder(args, disk.dir());
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_THAT(result.output, HasSubstr("learner exited with code"));
  EXPECT_THAT(result.output, HasSubstr("No space left on device"));
}

// On a full tmpfs a CSV takes rows until the page it ends in is full: its
// size is then a whole number of pages, and appends fail.
bool AppendsFail(const std::string& out) {
  std::error_code error;
  for (const std::string& csv :
       {RunDirectory(out).episodes(), RunDirectory(out).learner()}) {
    const uintmax_t size = fs::file_size(csv, error);
    if (!error && size > 0 && size % sysconf(_SC_PAGESIZE) == 0) return true;
  }
  return false;
}

TEST(FullDiskTest, ADiskFullForAWhilePausesTheRecordsAndLosesNone) {
  SmallDisk disk("full_pause", "32m");
  SKIP_WITHOUT_DISK(disk);
  const std::string out = disk.disk() + "/run";
  std::vector<std::string> argv = {PONDER_BINARY, "run", "--out=" + out};
  // Rows may wait a whole interval, most of the budget.
  for (const std::string& flag : Experiment("150s", "180s")) {
    argv.push_back(flag);
  }
  absl::StatusOr<ChildProcess> run = ChildProcess::Spawn(
      {.argv = argv, .log_path = disk.dir() + "/run.log", .name = "run"});
  ASSERT_TRUE(run.ok()) << run.status();
  ASSERT_TRUE(WaitUntil(*run, [&] { return BudgetRuns(out); }))
      << TailOfFile(disk.dir() + "/run.log", 20);
  disk.Fill();
  ASSERT_TRUE(WaitUntil(*run, [&] { return AppendsFail(out); }))
      << TailOfFile(disk.dir() + "/run.log", 20);
  absl::SleepFor(absl::Milliseconds(200));
  disk.Free();
  EXPECT_EQ(run->WaitFor(kPatienceS), 0)
      << TailOfFile(disk.dir() + "/run.log", 20);
  EXPECT_THAT(ReadFile(out + "/logs/learner.log").value_or(""),
              HasSubstr("the records that waited are written"));
  ExpectNoEpisodeLost(out);
}

TEST(FullDiskTest, ADiskThatStaysFullStopsTheRunResumably) {
  SmallDisk disk("full_stays", "32m");
  SKIP_WITHOUT_DISK(disk);
  const std::string out = disk.disk() + "/run";
  // The learner's log lies off the disk, as a container's does.
  std::vector<std::string> learner_argv = {
      PONDER_BINARY, "learner", "--out=" + out, "--bind=tcp://127.0.0.1:*"};
  for (const std::string& flag : Experiment("20s")) {
    learner_argv.push_back(flag);
  }
  const std::string learner_log = disk.dir() + "/learner.log";
  absl::StatusOr<ChildProcess> learner = ChildProcess::Spawn(
      {.argv = learner_argv, .log_path = learner_log, .name = "learner"});
  ASSERT_TRUE(learner.ok()) << learner.status();
  ASSERT_TRUE(WaitUntil(*learner, [&] { return ReadEndpoint(out).ok(); }));
  std::vector<std::string> actor_argv = {PONDER_BINARY, "actor",
                                         "--connect=" + *ReadEndpoint(out)};
  for (const std::string& flag : Experiment("20s")) actor_argv.push_back(flag);
  absl::StatusOr<ChildProcess> actor =
      ChildProcess::Spawn({.argv = actor_argv,
                           .log_path = disk.dir() + "/actor.log",
                           .name = "actor"});
  ASSERT_TRUE(actor.ok()) << actor.status();
  ASSERT_TRUE(WaitUntil(*learner, [&] {
    return fs::exists(RunDirectory(out).resume_state()) && BudgetRuns(out);
  })) << TailOfFile(learner_log, 20);
  disk.Fill();
  EXPECT_EQ(learner->WaitFor(kPatienceS), 1) << TailOfFile(learner_log, 20);
  actor->Stop(10.0);
  const std::string log = ReadFile(learner_log).value_or("");
  EXPECT_THAT(log, HasSubstr("stopping: its records could not be written"));
  EXPECT_THAT(log, HasSubstr("No space left on device"));
  EXPECT_THAT(log, HasSubstr("--resume"));
  // Checkpoints retried ever less often, and only the first few logged.
  EXPECT_LE(CountOf(log, "the checkpoint at"), 3) << log;
  EXPECT_FALSE(RunFinished(out));

  disk.Free();
  PonderResult resumed =
      RunPonder({"run", "--resume", "--out=" + out}, disk.dir());
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  ExpectNoEpisodeLost(out);
}

}  // namespace
}  // namespace ponder
