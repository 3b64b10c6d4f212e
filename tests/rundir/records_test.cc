#include "rundir/records.h"

#include <cstdint>
#include <limits>

#include "gtest/gtest.h"

namespace ponder {
namespace {

RunSummary FullSummary() {
  RunSummary s;
  s.env = "cartpole:time_limit=200";
  s.n_mcts = 8;
  s.seed = (uint64_t{1} << 63) + 1;  // above 2^53: must survive exactly
  s.schedule = Schedule::kAsync;
  s.budget_s = 500.0;
  s.budget_kind = BudgetKind::kModeled;
  s.cost_profile = "paper2019";
  s.final_performance = 186.7;
  s.final_window_episodes = 11;
  s.episodes = 120;
  s.unfinished_episodes = 1;
  s.real_steps = 9001;
  s.traces = 72008;
  s.traces_per_step = {8.000111, {20.5, 9.0, 1.0 / 3.0}};
  s.updates = 4242;
  s.weights_version = 121;
  s.samples_received = 9001;
  s.samples_dropped = 3;
  s.bad_messages = 2;
  s.overshoot_s = 0.125;
  s.refused_connections = 5;
  s.finished = true;
  return s;
}

TEST(RecordsTest, SummaryRoundTripsThroughText) {
  const RunSummary summary = FullSummary();
  absl::StatusOr<Json> parsed = ParseJson(DumpJson(ToJson(summary)));
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  RunSummary back;
  ASSERT_TRUE(FromJson(*parsed, &back).ok());
  EXPECT_EQ(back.env, summary.env);
  EXPECT_EQ(back.seed, summary.seed);
  EXPECT_EQ(back.schedule, Schedule::kAsync);
  EXPECT_EQ(back.budget_kind, BudgetKind::kModeled);
  EXPECT_EQ(back.cost_profile, "paper2019");
  EXPECT_EQ(back.final_performance, 186.7);
  EXPECT_EQ(back.traces, 72008);
  EXPECT_EQ(back.traces_per_step.mean, 8.000111);
  EXPECT_EQ(back.traces_per_step.by_episode_step,
            summary.traces_per_step.by_episode_step);
  EXPECT_EQ(back.weights_version, 121u);
  EXPECT_EQ(back.overshoot_s, 0.125);
  EXPECT_EQ(back.refused_connections, 5);
  EXPECT_TRUE(back.finished);
}

// Summaries written by older builds lack the keys added since; they read
// with those fields at their defaults, while every other key stays required.
TEST(RecordsTest, SummaryFromBeforeLaterKeysReads) {
  Json json = ToJson(FullSummary());
  json.erase("traces_per_step");
  json.erase("refused_connections");
  RunSummary back;
  ASSERT_TRUE(FromJson(json, &back).ok());
  EXPECT_EQ(back.traces_per_step.mean, 0.0);
  EXPECT_TRUE(back.traces_per_step.by_episode_step.empty());
  EXPECT_EQ(back.refused_connections, 0);
  EXPECT_EQ(back.episodes, 120);

  json["refused_connections"] = "several";
  absl::Status present_but_wrong = FromJson(json, &back);
  EXPECT_FALSE(present_but_wrong.ok());
  EXPECT_NE(present_but_wrong.message().find("refused_connections"),
            std::string::npos)
      << present_but_wrong;
}

TEST(RecordsTest, AbsentOptionalsAreNullAndReadBackAbsent) {
  RunSummary summary = FullSummary();
  summary.cost_profile.reset();
  summary.final_performance.reset();
  const Json json = ToJson(summary);
  EXPECT_TRUE(json["final_performance"].is_null());
  RunSummary back;
  ASSERT_TRUE(FromJson(json, &back).ok());
  EXPECT_FALSE(back.final_performance.has_value());
  EXPECT_FALSE(back.cost_profile.has_value());
}

TEST(RecordsTest, SummaryKeysKeepTheirDocumentedOrder) {
  const Json json = ToJson(FullSummary());
  std::vector<std::string> keys;
  for (const auto& [key, value] : json.items()) keys.push_back(key);
  ASSERT_GE(keys.size(), 3u);
  EXPECT_EQ(keys.front(), "env");
  EXPECT_EQ(keys.back(), "finished");
}

TEST(RecordsTest, ErrorsNameTheKey) {
  Json json = ToJson(FullSummary());
  json.erase("episodes");
  RunSummary back;
  absl::Status missing = FromJson(json, &back);
  EXPECT_TRUE(absl::IsNotFound(missing)) << missing;
  EXPECT_NE(missing.message().find("episodes"), std::string::npos);

  json = ToJson(FullSummary());
  json["budget_kind"] = "sundial";
  absl::Status unknown = FromJson(json, &back);
  EXPECT_FALSE(unknown.ok());
  EXPECT_NE(unknown.message().find("budget_kind"), std::string::npos);

  json = ToJson(FullSummary());
  json["traces_per_step"]["by_episode_step"][1] = "many";
  absl::Status inner = FromJson(json, &back);
  EXPECT_FALSE(inner.ok());
  EXPECT_NE(inner.message().find("by_episode_step"), std::string::npos)
      << inner;

  json = ToJson(FullSummary());
  json["updates"] = 1.5;
  absl::Status fractional = FromJson(json, &back);
  EXPECT_FALSE(fractional.ok());
  EXPECT_NE(fractional.message().find("updates"), std::string::npos);
}

TEST(RecordsTest, ProgressRoundTripsEveryState) {
  for (proto::RunState state :
       {proto::RUN_STATE_WAITING_FOR_ACTORS, proto::RUN_STATE_RUNNING,
        proto::RUN_STATE_FINISHING, proto::RUN_STATE_DONE,
        proto::RUN_STATE_FAILED}) {
    RunProgress progress;
    progress.time_s = 12.5;
    progress.budget_s = 60;
    progress.budget_kind = BudgetKind::kCpu;
    progress.episodes = 7;
    progress.recent_mean_return = 33.25;
    progress.traces_per_s = 5100.5;
    progress.weights_version = 8;
    progress.actors_joined = 2;
    progress.actors_expected = 2;
    progress.state = state;
    progress.heartbeat_unix_s = 1797000000.25;
    progress.pid = 4242;
    progress.host = "lab-3";
    RunProgress back;
    ASSERT_TRUE(FromJson(ToJson(progress), &back).ok());
    EXPECT_EQ(back.state, state);
    EXPECT_EQ(back.heartbeat_unix_s, 1797000000.25);
    EXPECT_EQ(back.pid, 4242);
    EXPECT_EQ(back.host, "lab-3");
    EXPECT_EQ(back.budget_kind, BudgetKind::kCpu);
    EXPECT_EQ(back.recent_mean_return, 33.25);
    EXPECT_EQ(back.traces_per_s, 5100.5);
    EXPECT_EQ(back.actors_joined, 2);
  }
  EXPECT_FALSE(ParseRunState("sleeping").ok());
}

TEST(RecordsTest, BudgetRoundTripsProcessesAndModeledSeconds) {
  BudgetReport budget;
  budget.kind = BudgetKind::kModeled;
  budget.cost_profile = "paper2019";
  budget.budget_check = "episode";
  budget.budget_s = 500;
  budget.elapsed_s = 501.5;
  budget.overshoot_s = 1.5;
  ProcessBudget learner;
  learner.name = "learner";
  learner.wall[TimeCategory::kLearn] = 3.0;
  learner.cpu[TimeCategory::kLearn] = 2.75;
  learner.modeled = CategorySeconds();
  (*learner.modeled)[TimeCategory::kLearn] = 250.0;
  learner.operations.updates = 1234;
  ProcessBudget actor = learner;
  actor.name = "actor-0";
  actor.operations.traces = 987654321012;
  budget.processes = {learner, actor};
  budget.total = actor;
  budget.total.name = "total";

  absl::StatusOr<Json> parsed = ParseJson(DumpJson(ToJson(budget)));
  ASSERT_TRUE(parsed.ok());
  EXPECT_DOUBLE_EQ((*parsed)["total"]["wall"]["total"].get<double>(), 3.0);
  BudgetReport back;
  absl::Status status = FromJson(*parsed, &back);
  ASSERT_TRUE(status.ok()) << status;
  ASSERT_EQ(back.processes.size(), 2u);
  EXPECT_EQ(back.processes[1].name, "actor-0");
  EXPECT_EQ(back.processes[1].operations.traces, 987654321012);
  ASSERT_TRUE(back.processes[0].modeled.has_value());
  EXPECT_EQ((*back.processes[0].modeled)[TimeCategory::kLearn], 250.0);
  EXPECT_EQ(back.total.cpu[TimeCategory::kLearn], 2.75);
  EXPECT_EQ(back.budget_check, "episode");

  budget.processes[1].operations.traces = -1;
  Json broken = ToJson(budget);
  broken["processes"][1]["operations"].erase("traces");
  absl::Status missing = FromJson(broken, &back);
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("processes[1]"), std::string::npos)
      << missing;
}

}  // namespace
}  // namespace ponder
