// The metrics' text, a run's families from its records, a sweep's from its
// directory, and their endpoint.
#include <filesystem>
#include <memory>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "metrics/metric_families.h"
#include "metrics/metrics_server.h"
#include "metrics/run_metrics.h"
#include "metrics/sweep_metrics.h"
#include "rundir/run_writer.h"
#include "sweepdir/sweep_config_file.h"
#include "sweepdir/sweep_directory.h"
#include "tests/testing/http_get.h"

namespace ponder {
namespace {

using ::ponder::testing_http::HttpGet;
using ::testing::HasSubstr;
using ::testing::Not;

TEST(MetricFamiliesTest, SamplesStandWithTheirFamilyAndLabelsAreEscaped) {
  MetricFamilies metrics;
  const MetricFamily episodes{"ponder_episodes_total", "counter", "Episodes."};
  metrics.Add(episodes, {{"run", "a"}}, 3);
  metrics.Add({"ponder_weights_version", "gauge", "Version."}, {}, 7);
  metrics.Add(episodes, {{"run", "say \"hi\"\\\n"}}, 0.5);
  EXPECT_EQ(
      metrics.Text({{"env", "cartpole"}}),
      "# HELP ponder_episodes_total Episodes.\n"
      "# TYPE ponder_episodes_total counter\n"
      "ponder_episodes_total{env=\"cartpole\",run=\"a\"} 3\n"
      "ponder_episodes_total{env=\"cartpole\",run=\"say \\\"hi\\\"\\\\\\n\"}"
      " 0.5\n"
      "# HELP ponder_weights_version Version.\n"
      "# TYPE ponder_weights_version gauge\n"
      "ponder_weights_version{env=\"cartpole\"} 7\n");
  MetricFamilies bare;
  bare.Add({"up", "gauge", "Up."}, {}, 1);
  EXPECT_THAT(bare.Text(), HasSubstr("\nup 1\n"));
}

TEST(RunMetricsTest, EveryFamilyFromTheRecords) {
  RunProgress progress;
  progress.time_s = 30;
  progress.budget_s = 100;
  progress.budget_kind = BudgetKind::kModeled;
  progress.weights_version = 12;
  progress.state = proto::RUN_STATE_RUNNING;
  RunSummary counts;
  counts.episodes = 40;
  counts.updates = 900;
  counts.skipped_updates = 2;
  counts.refused_connections = 1;
  counts.departures = 1;
  counts.checkpoint_failures = 3;
  BudgetReport budget;
  budget.processes.resize(2);
  budget.processes[0].name = "learner";
  budget.processes[1].name = "actor-0";
  budget.processes[1].processes = 2;
  budget.processes[1].wall[TimeCategory::kPlan] = 1.5;
  MetricFamilies metrics;
  AddRunMetrics({.progress = &progress,
                 .summary = &counts,
                 .budget = &budget,
                 .refused_hellos = 4},
                {{"env", "cartpole"}}, &metrics);
  const std::string text = metrics.Text();
  for (const char* line :
       {"ponder_episodes_total{env=\"cartpole\"} 40\n",
        "ponder_updates_total{env=\"cartpole\"} 900\n",
        "ponder_skipped_updates_total{env=\"cartpole\"} 2\n",
        "ponder_weights_version{env=\"cartpole\"} 12\n",
        "ponder_budget_spent_seconds{env=\"cartpole\",kind=\"modeled\"} 30\n",
        "ponder_budget_left_seconds{env=\"cartpole\",kind=\"modeled\"} 70\n",
        "ponder_process_seconds_total{env=\"cartpole\",process=\"actor-0\","
        "category=\"plan\",clock=\"wall\"} 1.5\n",
        "ponder_actors_admitted_total{env=\"cartpole\"} 2\n",
        "ponder_actors_departed_total{env=\"cartpole\"} 1\n",
        "ponder_actors_refused_total{env=\"cartpole\"} 5\n",
        "ponder_checkpoint_failures_total{env=\"cartpole\"} 3\n",
        "ponder_bad_messages_total{env=\"cartpole\"} 0\n",
        "ponder_run_state{env=\"cartpole\",state=\"running\"} 1\n",
        "ponder_run_state{env=\"cartpole\",state=\"done\"} 0\n"}) {
    EXPECT_THAT(text, HasSubstr(line));
  }
  // No modeled seconds without a modeled report.
  EXPECT_THAT(text, Not(HasSubstr("clock=\"modeled\"")));
}

TEST(RunMetricsTest, ALiveRunOfASweepCountsEpisodesFromItsProgress) {
  RunProgress progress;
  progress.episodes = 9;
  MetricFamilies metrics;
  AddRunMetrics({.progress = &progress}, {}, &metrics);
  const std::string text = metrics.Text();
  EXPECT_THAT(text, HasSubstr("\nponder_episodes_total 9\n"));
  EXPECT_THAT(text, Not(HasSubstr("ponder_updates_total")));
}

TEST(SweepMetricsTest, RunsByStateAndEachStartedRunsMetrics) {
  const std::string sweep = testing::TempDir() + "/sweep";
  std::filesystem::remove_all(sweep);
  SweepConfig spec;
  spec.n_mcts = {2, 8};
  spec.seeds = {1};
  spec.settings["env"] = "cartpole";
  std::filesystem::create_directories(sweep);
  ASSERT_TRUE(WriteSweepConfig(sweep, spec).ok());
  std::unique_ptr<RunWriter> writer =
      *RunWriter::Create(SweepDirectory(sweep).Run("n2-s1"), RunConfig());
  RunSummary summary;
  summary.episodes = 5;
  summary.finished = true;
  ASSERT_TRUE(writer->WriteSummary(summary).ok());
  ASSERT_TRUE(writer->WriteBudget(BudgetReport{}).ok());
  const std::string text = SweepMetricsText(sweep);
  EXPECT_THAT(text, HasSubstr("ponder_sweep_up 1\n"));
  EXPECT_THAT(text, HasSubstr("ponder_sweep_runs{state=\"finished\"} 1\n"));
  EXPECT_THAT(text, HasSubstr("ponder_sweep_runs{state=\"not started\"} 1\n"));
  EXPECT_THAT(
      text,
      HasSubstr("ponder_episodes_total{run=\"n2-s1\",env=\"cartpole\"} 5\n"));
  EXPECT_THAT(text, Not(HasSubstr("n8-s1")));
  EXPECT_THAT(SweepMetricsText(sweep + "/none"),
              HasSubstr("ponder_sweep_up 0"));
}

TEST(MetricsServerTest, ServesWhatWasLastPublishedAtMetricsOnly) {
  PublishedMetrics published;
  published.SetConstantLabels({{"run_id", "00ff"}});
  absl::StatusOr<std::unique_ptr<MetricsServer>> server =
      MetricsServer::Start(HttpBind{}, [&] { return published.Text(); });
  ASSERT_TRUE(server.ok()) << server.status();
  const std::string url = (*server)->url();
  ASSERT_THAT(url, HasSubstr("http://127.0.0.1:"));
  const int port = std::stoi(url.substr(url.rfind(':') + 1));
  MetricFamilies metrics;
  metrics.Add({"ponder_episodes_total", "counter", "Episodes."}, {}, 1);
  published.Publish(metrics);
  const auto scraped = HttpGet(port, "/metrics");
  EXPECT_EQ(scraped.status, 200);
  EXPECT_THAT(scraped.headers, HasSubstr("text/plain; version=0.0.4"));
  EXPECT_THAT(scraped.body,
              HasSubstr("ponder_episodes_total{run_id=\"00ff\"} 1\n"));
  EXPECT_EQ(HttpGet(port, "/").status, 404);
}

TEST(MetricsServerTest, ABindThatCannotBeHadIsAnError) {
  EXPECT_FALSE(ParseHttpBind("localhost:99999", "--metrics_bind").ok());
  EXPECT_FALSE(ParseHttpBind(":80", "--metrics_bind").ok());
  EXPECT_EQ(ParseHttpBind("9100", "--metrics_bind")->host, "127.0.0.1");
  EXPECT_EQ(ParseHttpBind("[::1]:9100", "--metrics_bind")->host, "::1");
  absl::StatusOr<std::unique_ptr<MetricsServer>> first =
      MetricsServer::Start(HttpBind{}, [] { return std::string(); });
  ASSERT_TRUE(first.ok());
  const std::string url = (*first)->url();
  const int port = std::stoi(url.substr(url.rfind(':') + 1));
  absl::StatusOr<std::unique_ptr<MetricsServer>> second =
      MetricsServer::Start(HttpBind{.host = "127.0.0.1", .port = port},
                           [] { return std::string(); });
  ASSERT_FALSE(second.ok());
  EXPECT_THAT(second.status().message(), HasSubstr("cannot listen on"));
}

}  // namespace
}  // namespace ponder
