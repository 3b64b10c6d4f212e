// A run directory has one writer and holds only its own run, end to end
// with real processes: a learner stopped for longer than a heartbeat was
// once trusted keeps its run (a second learner or resume is refused, naming
// it, and no episode is lost); links planted in the run directory are
// replaced or refused, never followed; `ponder learner` refuses a foreign
// directory; a resume point is bound to its run, its settings and its CSVs;
// a finished run whose final checkpoint failed exits 0 and can be resumed.
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "common/file_util.h"
#include "common/json.h"
#include "experiment/child_process.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "rundir/records.h"
#include "rundir/run_directory.h"
#include "rundir/run_reader.h"
#include "settings/experiment_settings.h"
#include "tests/testing/ponder_process.h"
#include "tests/testing/processes.h"
#include "tests/testing/run_checks.h"

namespace ponder {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Sync and modeled, resume points every 15 s of the budget. 240 s of budget
// (a few seconds of wall time) so that a test catches the run midway: a
// 60 s run once ended within the learner's first progress report (0.5 s)
// on an idle machine.
std::vector<std::string> RunFlags(const std::string& out,
                                  const std::string& seed = "--seed=5") {
  return {PONDER_BINARY,
          "run",
          "--env=cartpole",
          "--n_mcts=4",
          seed,
          "--budget_kind=modeled",
          "--cost_profile=paper2019",
          "--budget=240s",
          "--checkpoint_every=15s",
          "--out=" + out};
}

absl::StatusOr<ChildProcess> StartRun(const std::string& dir,
                                      const std::string& out,
                                      const std::string& seed = "--seed=5") {
  return ChildProcess::Spawn({.argv = RunFlags(out, seed),
                              .log_path = dir + "/run.log",
                              .name = "ponder run"});
}

// A run stopped (SIGTERM to its learner) after its first resume point.
void MakeStoppedRun(const std::string& dir, const std::string& out) {
  absl::StatusOr<ChildProcess> run = StartRun(dir, out);
  ASSERT_TRUE(run.ok()) << run.status();
  ASSERT_TRUE(WaitUntil(*run, [&] {
    return fs::exists(RunDirectory(out).resume_state()) && BudgetRuns(out);
  })) << TailOfFile(dir + "/run.log", 20);
  absl::StatusOr<RunProgress> progress = ReadRunProgress(out);
  ASSERT_TRUE(progress.ok());
  ASSERT_EQ(kill(progress->pid, SIGTERM), 0);
  ASSERT_EQ(run->WaitFor(kPatienceS), 1) << TailOfFile(dir + "/run.log", 20);
  ASSERT_FALSE(RunFinished(out));
}

std::string Text(const std::string& path) {
  return ReadFile(path).value_or("(unreadable)");
}

TEST(RunFilesTest, ALearnerStoppedForLongKeepsItsRunToItself) {
  const std::string dir = FreshDir("lock_sigstop");
  const std::string out = dir + "/run";
  absl::StatusOr<ChildProcess> run = StartRun(dir, out);
  ASSERT_TRUE(run.ok()) << run.status();
  ASSERT_TRUE(WaitUntil(*run, [&] { return BudgetRuns(out); }))
      << TailOfFile(dir + "/run.log", 20);
  absl::StatusOr<RunProgress> progress = ReadRunProgress(out);
  ASSERT_TRUE(progress.ok());
  const pid_t learner = static_cast<pid_t>(progress->pid);
  // Longer than the 10 s without a heartbeat after which a learner once
  // counted as dead.
  ASSERT_EQ(kill(learner, SIGSTOP), 0);
  absl::SleepFor(absl::Seconds(12));
  const std::string holder = absl::StrCat("pid ", learner, " on ");

  PonderResult resume = RunPonder({"run", "--resume", "--out=" + out}, dir);
  EXPECT_EQ(resume.exit_code, 2) << resume.output;
  EXPECT_THAT(resume.output, HasSubstr("is still running"));
  EXPECT_THAT(resume.output, HasSubstr(holder));
  EXPECT_THAT(resume.output, HasSubstr("learner.lock"));

  absl::StatusOr<ExperimentConfig> config = ReadRunConfig(out);
  ASSERT_TRUE(config.ok()) << config.status();
  std::vector<std::string> second = {"learner", "--resume", "--out=" + out,
                                     "--bind=tcp://127.0.0.1:*"};
  for (std::string& flag : ToFlagArgs(*config)) second.push_back(flag);
  PonderResult learner2 = RunPonder(second, dir);
  EXPECT_EQ(learner2.exit_code, 2) << learner2.output;
  EXPECT_THAT(learner2.output, HasSubstr("another learner works on the run"));
  EXPECT_THAT(learner2.output, HasSubstr(holder));

  ASSERT_EQ(kill(learner, SIGCONT), 0);
  EXPECT_EQ(run->WaitFor(kPatienceS), 0) << TailOfFile(dir + "/run.log", 20);
  ExpectNoEpisodeLost(out);
}

TEST(RunFilesTest, LinksPlantedInTheRunAreNeverFollowed) {
  const std::string dir = FreshDir("links");
  const std::string stopped = dir + "/stopped";
  MakeStoppedRun(dir, stopped);
  const std::string victim = dir + "/victim";
  const std::string victims = dir + "/victims";
  fs::create_directories(victims);
  auto fresh_copy = [&](const std::string& name) {
    const std::string out = dir + "/" + name;
    fs::copy(stopped, out, fs::copy_options::recursive);
    std::ofstream(victim) << "the victim's own words\n";
    return out;
  };

  // Links at the names of files it replaces: the links go, the victim stays.
  {
    const std::string out = fresh_copy("replaced");
    const RunDirectory run(out);
    fs::create_symlink(victim, run.progress() + ".tmp");
    fs::remove(run.progress());
    fs::create_symlink(victim, run.progress());
    fs::create_symlink(victim, run.resume_state() + ".tmp");
    PonderResult resumed = RunPonder({"run", "--resume", "--out=" + out}, dir);
    EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
    EXPECT_EQ(Text(victim), "the victim's own words\n");
    EXPECT_FALSE(fs::is_symlink(run.progress()));
    ExpectNoEpisodeLost(out);
  }
  // Links at the names of files it appends to, or folders it writes in:
  // refused, naming them.
  struct Case {
    std::string name;
    std::string link;  // within the run directory
  };
  for (const Case& c :
       {Case{"episodes", "episodes.csv"}, Case{"checkpoints", "checkpoints"},
        Case{"log", "logs/learner.log"}}) {
    const std::string out = fresh_copy(c.name);
    const std::string link = out + "/" + c.link;
    const std::string target =
        c.name == "checkpoints" ? victims + "/checkpoints" : victim;
    if (c.name == "checkpoints")
      fs::copy(link, target, fs::copy_options::recursive);
    if (c.name == "episodes")
      fs::copy_file(link, victim, fs::copy_options::overwrite_existing);
    const std::string before =
        c.name == "checkpoints" ? Text(target + "/resume.pb") : Text(victim);
    fs::remove_all(link);
    fs::create_symlink(target, link);
    PonderResult resumed = RunPonder({"run", "--resume", "--out=" + out}, dir);
    EXPECT_NE(resumed.exit_code, 0) << c.name << "\n" << resumed.output;
    EXPECT_THAT(resumed.output, HasSubstr(link)) << c.name;
    EXPECT_EQ(
        c.name == "checkpoints" ? Text(target + "/resume.pb") : Text(victim),
        before)
        << c.name;
    if (c.name == "checkpoints") {
      EXPECT_EQ(std::distance(fs::directory_iterator(target),
                              fs::directory_iterator()),
                std::distance(fs::directory_iterator(stopped + "/checkpoints"),
                              fs::directory_iterator()));
    }
  }
}

TEST(RunFilesTest, ALearnerRefusesADirectoryThatHoldsNoRunOfItsOwn) {
  const std::string dir = FreshDir("foreign");
  const std::string out = dir + "/theirs";
  fs::create_directories(out + "/photos");
  std::ofstream(out + "/notes.txt") << "not a run\n";
  for (bool resume : {false, true}) {
    std::vector<std::string> args = {"learner", "--out=" + out,
                                     "--bind=tcp://127.0.0.1:*"};
    if (resume) args.push_back("--resume");
    PonderResult refused = RunPonder(args, dir);
    EXPECT_EQ(refused.exit_code, 2) << refused.output;
    EXPECT_THAT(refused.output, HasSubstr("is not empty and holds no run"));
    EXPECT_FALSE(fs::exists(out + "/config.json"));
    EXPECT_FALSE(fs::exists(out + "/checkpoints"));
    EXPECT_FALSE(fs::exists(out + "/learner.lock"));
    EXPECT_EQ(Text(out + "/notes.txt"), "not a run\n");
  }
}

// config.json's "settings", edited by `edit`.
void EditSettings(const std::string& out,
                  const std::function<void(Json&)>& edit) {
  const std::string path = RunDirectory(out).config();
  absl::StatusOr<Json> json = ParseJson(Text(path));
  ASSERT_TRUE(json.ok()) << json.status();
  edit((*json)["settings"]);
  ASSERT_TRUE(WriteFileAtomically(path, DumpJson(*json)).ok());
}

TEST(RunFilesTest, AResumePointIsBoundToItsRunItsSettingsAndItsRecords) {
  const std::string dir = FreshDir("bound");
  const std::string mine = dir + "/mine";
  MakeStoppedRun(dir, mine);
  // Another run, to the end.
  const std::string other = dir + "/other";
  absl::StatusOr<ChildProcess> run = StartRun(dir, other, "--seed=6");
  ASSERT_TRUE(run.ok());
  ASSERT_EQ(run->WaitFor(kPatienceS), 0) << TailOfFile(dir + "/run.log", 20);

  struct Case {
    std::string name;
    std::function<void(const std::string&)> change;
    std::string says;
  };
  const std::vector<Case> cases = {
      {"budget_x10",
       [](const std::string& out) {
         EditSettings(out, [](Json& s) { s["budget_s"] = 2400.0; });
       },
       "setting budget is "},
      {"n_mcts",
       [](const std::string& out) {
         EditSettings(out, [](Json& s) { s["n_mcts"] = 8; });
       },
       "setting n_mcts is 8"},
      {"resume_point",
       [&](const std::string& out) {
         for (const auto& entry :
              fs::directory_iterator(out + "/checkpoints")) {
           if (entry.path().filename().string().starts_with("resume")) {
             fs::remove(entry.path());
           }
         }
         for (const auto& entry :
              fs::directory_iterator(other + "/checkpoints")) {
           if (entry.path().filename().string().starts_with("resume")) {
             fs::copy_file(entry.path(), out + "/checkpoints/" +
                                             entry.path().filename().string());
           }
         }
         fs::copy_file(other + "/episodes.csv", out + "/episodes.csv",
                       fs::copy_options::overwrite_existing);
         fs::copy_file(other + "/learner.csv", out + "/learner.csv",
                       fs::copy_options::overwrite_existing);
       },
       "belongs to another run"},
      {"csv",
       [&](const std::string& out) {
         fs::copy_file(other + "/episodes.csv", out + "/episodes.csv",
                       fs::copy_options::overwrite_existing);
       },
       "rows its resume point recorded"},
  };
  for (const Case& c : cases) {
    const std::string out = dir + "/" + c.name;
    fs::copy(mine, out, fs::copy_options::recursive);
    c.change(out);
    const std::string episodes = Text(out + "/episodes.csv");
    PonderResult resumed = RunPonder({"run", "--resume", "--out=" + out}, dir);
    EXPECT_NE(resumed.exit_code, 0) << c.name << "\n" << resumed.output;
    EXPECT_THAT(resumed.output, HasSubstr(c.says)) << c.name;
    EXPECT_EQ(Text(out + "/episodes.csv"), episodes) << c.name;
  }
  // Untouched, the run resumes to its end.
  PonderResult resumed = RunPonder({"run", "--resume", "--out=" + mine}, dir);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  ExpectNoEpisodeLost(mine);
}

TEST(RunFilesTest, AFinishedRunWithoutItsFinalCheckpointSucceedsAndResumes) {
  const std::string dir = FreshDir("final_checkpoint");
  const std::string out = dir + "/run";
  absl::StatusOr<ChildProcess> run = StartRun(dir, out);
  ASSERT_TRUE(run.ok()) << run.status();
  // A folder where the final checkpoint goes: it cannot be written.
  ASSERT_TRUE(WaitUntil(*run, [&] { return BudgetRuns(out); }));
  fs::create_directories(RunDirectory(out).final_checkpoint());
  ASSERT_EQ(run->WaitFor(kPatienceS), 0) << TailOfFile(dir + "/run.log", 20);
  const std::string output = Text(dir + "/run.log");
  EXPECT_THAT(output, HasSubstr("final performance"));
  EXPECT_THAT(output, HasSubstr("its final checkpoint could not be written"));
  EXPECT_TRUE(RunFinished(out));

  PonderResult resumed = RunPonder({"run", "--resume", "--out=" + out}, dir);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_TRUE(fs::is_regular_file(RunDirectory(out).final_checkpoint()));
  ExpectNoEpisodeLost(out);
}

}  // namespace
}  // namespace ponder
