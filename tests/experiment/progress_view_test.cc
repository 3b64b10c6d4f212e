#include "experiment/progress_view.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(ProgressViewTest, LineShowsEveryField) {
  RunProgress progress;
  progress.time_s = 30;
  progress.budget_s = 60;
  progress.budget_kind = BudgetKind::kCpu;
  progress.episodes = 40;
  progress.recent_mean_return = 120.5;
  progress.traces_per_s = 51000;
  progress.updates_per_s = 900;
  progress.weights_version = 41;
  progress.actors_joined = 1;
  progress.actors_expected = 1;
  progress.state = proto::RUN_STATE_RUNNING;
  const std::string line = FormatProgressLine(progress, 10);
  EXPECT_THAT(line, HasSubstr(ProgressBar(0.5, 10)));
  EXPECT_THAT(line, HasSubstr("cpu"));
  EXPECT_THAT(line, HasSubstr("40 episodes"));
  EXPECT_THAT(line, HasSubstr("120.5"));
  EXPECT_THAT(line, HasSubstr(HumanRate(51000) + " traces/s"));
  EXPECT_THAT(line, HasSubstr("900 updates/s"));
  EXPECT_THAT(line, HasSubstr("v41"));
  EXPECT_THAT(line, Not(HasSubstr("running")));
  progress.state = proto::RUN_STATE_FINISHING;
  EXPECT_THAT(FormatProgressLine(progress, 10), HasSubstr("| finishing"));
}

TEST(ProgressViewTest, WaitingShowsActorsAndNoReturnIsADash) {
  RunProgress waiting;
  waiting.budget_s = 60;
  waiting.actors_joined = 1;
  waiting.actors_expected = 3;
  waiting.state = proto::RUN_STATE_WAITING_FOR_ACTORS;
  EXPECT_THAT(FormatProgressLine(waiting, 10), HasSubstr("1/3"));
  waiting.state = proto::RUN_STATE_RUNNING;
  EXPECT_THAT(FormatProgressLine(waiting, 10), HasSubstr("return -"));
}

TEST(ProgressViewTest, SummarySaysWhetherTheRunFinished) {
  RunSummary summary;
  summary.env = "cartpole";
  summary.n_mcts = 8;
  summary.schedule = Schedule::kAsync;
  summary.final_performance = 99.5;
  const std::string finished_not = FormatRunSummary(summary);
  EXPECT_THAT(finished_not, HasSubstr("NOT finished"));
  EXPECT_THAT(finished_not, HasSubstr("async"));
  EXPECT_THAT(finished_not, HasSubstr("99.50"));
  summary.finished = true;
  summary.final_performance.reset();
  EXPECT_THAT(FormatRunSummary(summary), Not(HasSubstr("NOT")));
  EXPECT_THAT(FormatRunSummary(summary), HasSubstr("n/a"));
}

TEST(ProgressViewTest, ADeadRunReadsAsDeadNotRunning) {
  RunProgress progress;
  progress.state = proto::RUN_STATE_RUNNING;
  progress.time_s = 12.4;
  progress.budget_s = 20;
  RunLiveness liveness;
  liveness.liveness = Liveness::kLive;
  liveness.progress = progress;
  EXPECT_EQ(FormatRunStanding(liveness), "12/20 s");
  liveness.liveness = Liveness::kDead;
  liveness.reason = "its learner (pid 7) is no longer running";
  EXPECT_EQ(FormatRunStanding(liveness),
            "dead: its learner (pid 7) is no longer running");
  EXPECT_EQ(FormatRunStanding(RunLiveness()), "starting");
}

TEST(ProgressBarTest, FillsInProportionAndClamps) {
  EXPECT_EQ(ProgressBar(0.0, 4), "[....]");
  EXPECT_EQ(ProgressBar(0.5, 4), "[##..]");
  EXPECT_EQ(ProgressBar(1.7, 4), "[####]");
  EXPECT_EQ(ProgressBar(-1.0, 4), "[....]");
  EXPECT_THAT(HumanRate(2.5e6), HasSubstr("M"));
  EXPECT_THAT(HumanRate(900), Not(HasSubstr("k")));
}

}  // namespace
}  // namespace ponder
