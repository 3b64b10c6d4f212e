// Crashes of real learner and actor processes: kill -9 of either, a new
// learner where a dead one was, a run directory that already holds a run,
// and a run resumed from its resume point.
#include <signal.h>

#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "common/clock.h"
#include "gtest/gtest.h"
#include "tests/e2e/cluster.h"
#include "tests/testing/sanitizers.h"

namespace ponder {
namespace {

// Waits until the run's progress.json says `state` (or 60 s pass, more
// under ASan).
bool AwaitState(const Cluster& cluster, const std::string& state) {
  const double give_up = MonotonicSeconds() + 60.0 * kHangGuardScale;
  while (MonotonicSeconds() < give_up) {
    // The learner may be replacing the file: read quietly.
    absl::StatusOr<Json> progress =
        ParseJson(cluster.ReadText("progress.json"));
    if (progress.ok() &&
        JsonGet<std::string>(*progress, "state").value_or("") == state) {
      return true;
    }
    absl::SleepFor(absl::Milliseconds(50));
  }
  return false;
}

bool AwaitFile(const std::string& path) {
  const double give_up = MonotonicSeconds() + 120.0 * kHangGuardScale;
  while (MonotonicSeconds() < give_up) {
    if (std::filesystem::exists(path)) return true;
    absl::SleepFor(absl::Milliseconds(20));
  }
  return false;
}

TEST(CrashTest, ActorsNoticeAKilledLearnerLongBeforeTheirSilenceTimeout) {
  Cluster cluster("learner_killed");
  cluster.StartLearner({"--actors=1", "--budget=120s"});
  // A silence timeout far beyond what the test waits: only the dropped
  // connection can end the actor in time.
  const int actor = cluster.StartActor({"--learner_timeout=300s"});
  ASSERT_TRUE(AwaitState(cluster, "running")) << cluster.LearnerLog();
  cluster.learner().Signal(SIGKILL);
  EXPECT_EQ(cluster.WaitActor(actor, /*timeout_s=*/60), 1);
  const std::string log = cluster.ActorLog(actor);
  EXPECT_NE(log.find("the learner is gone"), std::string::npos) << log;
}

TEST(CrashTest, ActorsOfADeadLearnerNeverJoinItsSuccessorsRun) {
  Cluster cluster("successor");
  cluster.UseEndpoint(cluster.IpcEndpoint());
  cluster.StartLearner({"--actors=1", "--budget=120s"});
  const int old_actor = cluster.StartActor({"--learner_timeout=300s"});
  ASSERT_TRUE(AwaitState(cluster, "running")) << cluster.LearnerLog();
  cluster.learner().Signal(SIGKILL);
  ASSERT_NE(cluster.WaitLearner(), 0);
  // Another run comes up at the same endpoint, in another directory.
  std::filesystem::remove_all(cluster.run_dir());
  cluster.StartLearner({"--actors=1", "--budget=3s"});
  EXPECT_EQ(cluster.WaitActor(old_actor, /*timeout_s=*/60), 1);
  EXPECT_NE(cluster.ActorLog(old_actor).find("the learner is gone"),
            std::string::npos)
      << cluster.ActorLog(old_actor);
  // The new run still gets its own actor and finishes.
  const int new_actor = cluster.StartActor({});
  EXPECT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
  EXPECT_EQ(cluster.WaitActor(new_actor), 0) << cluster.ActorLog(new_actor);
  Json summary = cluster.ReadJson("summary.json");
  EXPECT_TRUE(JsonGet<bool>(summary, "finished").value_or(false));
}

TEST(CrashTest, ALearnerRefusesADirectoryHoldingARunUnlessResuming) {
  Cluster cluster("existing");
  cluster.StartLearner({"--actors=1", "--budget=1s"});
  const int actor = cluster.StartActor({});
  ASSERT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
  ASSERT_EQ(cluster.WaitActor(actor), 0);
  const std::string episodes = cluster.ReadText("episodes.csv");
  cluster.StartLearner({"--actors=1", "--budget=1s"}, /*refused=*/true);
  EXPECT_EQ(cluster.WaitLearner(), 2);
  EXPECT_NE(cluster.LearnerLog().find("already holds a run"), std::string::npos)
      << cluster.LearnerLog();
  // A finished run is not resumed either, and nothing was touched.
  cluster.StartLearner({"--actors=1", "--budget=1s", "--resume"},
                       /*refused=*/true);
  EXPECT_EQ(cluster.WaitLearner(), 2);
  EXPECT_NE(cluster.LearnerLog().find("has finished"), std::string::npos)
      << cluster.LearnerLog();
  EXPECT_EQ(cluster.ReadText("episodes.csv"), episodes);
}

TEST(CrashTest, AResumeWithOtherSettingsIsRefusedNamingTheSetting) {
  Cluster cluster("other_settings");
  cluster.StartLearner({"--actors=1", "--budget=60s"});
  const int actor = cluster.StartActor({});
  ASSERT_TRUE(AwaitState(cluster, "running")) << cluster.LearnerLog();
  cluster.learner().Signal(SIGKILL);
  cluster.WaitActor(actor, 60);
  cluster.StartLearner({"--actors=1", "--budget=60s", "--n_mcts=3", "--resume"},
                       /*refused=*/true);
  EXPECT_EQ(cluster.WaitLearner(), 2);
  EXPECT_NE(cluster.LearnerLog().find("setting n_mcts"), std::string::npos)
      << cluster.LearnerLog();
}

// The experiment of the resume tests: sync and modeled, so that it is
// deterministic, with resume points every 20 modeled seconds.
std::vector<std::string> ModeledRun() {
  return {"--actors=1",    "--env=cartpole",        "--n_mcts=4",
          "--seed=11",     "--budget_kind=modeled", "--cost_profile=paper2019",
          "--budget=120s", "--checkpoint_every=20s"};
}

std::vector<std::string> With(std::vector<std::string> args,
                              const std::string& more) {
  args.push_back(more);
  return args;
}

TEST(CrashTest, AModeledSyncRunResumedAfterKill9EndsAsIfNeverStopped) {
  Cluster whole("resume_whole");
  whole.StartLearner(ModeledRun());
  const int actor = whole.StartActor(ModeledRun());
  ASSERT_EQ(whole.WaitLearner(120), 0)
      << whole.LearnerLog() << whole.ActorLog(actor);
  ASSERT_EQ(whole.WaitActor(actor), 0) << whole.ActorLog(actor);

  Cluster killed("resume_killed");
  killed.StartLearner(ModeledRun());
  const int first = killed.StartActor(ModeledRun());
  ASSERT_TRUE(AwaitFile(killed.run_dir() + "/checkpoints/resume.pb"))
      << killed.LearnerLog();
  killed.learner().Signal(SIGKILL);
  killed.WaitActor(first, 60);
  killed.StartLearner(With(ModeledRun(), "--resume"));
  const int second = killed.StartActor(ModeledRun());
  ASSERT_EQ(killed.WaitLearner(120), 0) << killed.LearnerLog();
  EXPECT_EQ(killed.WaitActor(second), 0) << killed.ActorLog(second);
  EXPECT_NE(killed.LearnerLog().find("resuming at"), std::string::npos);

  for (const char* file : {"episodes.csv", "learner.csv"}) {
    EXPECT_EQ(killed.ReadText(file), whole.ReadText(file)) << file;
  }
  Json a = whole.ReadJson("summary.json");
  Json b = killed.ReadJson("summary.json");
  EXPECT_TRUE(JsonGet<bool>(b, "finished").value_or(false));
  for (const char* key : {"final_performance", "episodes", "updates", "traces",
                          "real_steps", "weights_version"}) {
    EXPECT_EQ(DumpJson(a[key]), DumpJson(b[key])) << key;
  }
  Json budget_a = whole.ReadJson("budget.json");
  Json budget_b = killed.ReadJson("budget.json");
  EXPECT_EQ(DumpJson(budget_a["elapsed_s"]), DumpJson(budget_b["elapsed_s"]));
  EXPECT_EQ(DumpJson(budget_a["total"]["modeled"]),
            DumpJson(budget_b["total"]["modeled"]));
}

TEST(CrashTest, AStoppedRunResumesFromWhereItStopped) {
  Cluster cluster("resume_stopped");
  cluster.StartLearner({"--actors=1", "--budget=6s"});
  const int first = cluster.StartActor({});
  ASSERT_TRUE(AwaitState(cluster, "running")) << cluster.LearnerLog();
  absl::SleepFor(absl::Seconds(2));
  cluster.learner().Signal(SIGTERM);
  ASSERT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
  cluster.WaitActor(first);
  Json stopped = cluster.ReadJson("summary.json");
  ASSERT_FALSE(JsonGet<bool>(stopped, "finished").value_or(true));
  const int64_t episodes_before =
      JsonGet<int64_t>(stopped, "episodes").value_or(-1);

  cluster.StartLearner({"--actors=1", "--budget=6s", "--resume"});
  const int second = cluster.StartActor({});
  ASSERT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
  EXPECT_EQ(cluster.WaitActor(second), 0);
  Json resumed = cluster.ReadJson("summary.json");
  EXPECT_TRUE(JsonGet<bool>(resumed, "finished").value_or(false));
  EXPECT_GT(JsonGet<int64_t>(resumed, "episodes").value_or(-1),
            episodes_before);
  // The whole run is charged once: the two processes' wall seconds add up
  // to the budget.
  Json budget = cluster.ReadJson("budget.json");
  EXPECT_NEAR(JsonGet<double>(budget, "elapsed_s").value_or(0), 6.0, 1.5);
  // Episode numbers go on; none repeats.
  const std::string csv = cluster.ReadText("episodes.csv");
  EXPECT_EQ(csv.find("actor-0,0,", csv.find("actor-0,0,") + 1),
            std::string::npos);
}

TEST(CrashTest, AKilledActorNeitherEndsTheRunNorDelaysItsEnd) {
  Cluster cluster("actor_killed");
  cluster.StartLearner({"--actors=2", "--budget=8s"});
  const int doomed = cluster.StartActor({});
  const int survivor = cluster.StartActor({});
  ASSERT_TRUE(AwaitState(cluster, "running")) << cluster.LearnerLog();
  absl::SleepFor(absl::Seconds(2));
  cluster.actor(doomed).Signal(SIGKILL);
  EXPECT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
  EXPECT_EQ(cluster.WaitActor(survivor), 0) << cluster.ActorLog(survivor);
  Json summary = cluster.ReadJson("summary.json");
  EXPECT_TRUE(JsonGet<bool>(summary, "finished").value_or(false));
  EXPECT_EQ(JsonGet<int64_t>(summary, "departures").value_or(-1), 1)
      << cluster.LearnerLog();
  // The learner waited for the survivor's final report only, not for the
  // grace it gives a missing one (3 s).
  EXPECT_LT(JsonGet<double>(summary, "overshoot_s").value_or(99), 3.0);
  EXPECT_NE(cluster.LearnerLog().find("connection dropped"), std::string::npos)
      << cluster.LearnerLog();
}

TEST(CrashTest, AReplacementActorTakesTheDeadOnesSlotAndContinuesIt) {
  Cluster cluster("replacement");
  cluster.StartLearner({"--actors=1", "--budget=10s"});
  const int doomed = cluster.StartActor({});
  ASSERT_TRUE(AwaitState(cluster, "running")) << cluster.LearnerLog();
  absl::SleepFor(absl::Seconds(2));
  cluster.actor(doomed).Signal(SIGKILL);
  const int replacement = cluster.StartActor({});
  EXPECT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
  EXPECT_EQ(cluster.WaitActor(replacement), 0)
      << cluster.ActorLog(replacement) << cluster.LearnerLog();
  EXPECT_NE(cluster.LearnerLog().find("a replacement took"), std::string::npos)
      << cluster.LearnerLog();
  Json budget = cluster.ReadJson("budget.json");
  EXPECT_EQ(JsonGet<int64_t>(budget["processes"][1], "processes").value_or(0),
            2);
  // The replacement's episodes continue the slot's numbering.
  const std::string csv = cluster.ReadText("episodes.csv");
  EXPECT_EQ(csv.find("actor-0,0,", csv.find("actor-0,0,") + 1),
            std::string::npos);
}

}  // namespace
}  // namespace ponder
