// `ponder serve`'s server and data on real directories written by the run
// and sweep directories' writers: what it tells apart, what it refuses,
// what its JSON holds.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "absl/strings/str_cat.h"
#include "common/json.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "rundir/csv_rows.h"
#include "rundir/run_directory.h"
#include "rundir/run_writer.h"
#include "serve/page_server.h"
#include "serve/run_page_data.h"
#include "serve/served_directory.h"
#include "serve/sweep_page_data.h"
#include "sweepdir/sweep_config_file.h"
#include "sweepdir/sweep_directory.h"
#include "tests/testing/http_get.h"

namespace ponder {
namespace {

using ::ponder::testing_http::HttpGet;
using ::testing::HasSubstr;
using ::testing::Not;

std::string FreshDir(const std::string& name) {
  const std::string dir = testing::TempDir() + "/" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

SweepConfig OneNmcts() {
  SweepConfig spec;
  spec.n_mcts = {8};
  return spec;
}

// A finished run of `episodes` episodes of return `each`, with a half-written
// line after its last row if `cut`.
void WriteRun(const std::string& dir, int episodes, double each, bool finished,
              bool cut = false) {
  RunConfig config;
  config.settings.budget_seconds = 10.0;
  std::unique_ptr<RunWriter> writer = *RunWriter::Create(dir, config);
  for (int i = 0; i < episodes; ++i) {
    EpisodeRow row;
    row.time_s = i;
    row.actor = "actor-0";
    row.episode = i;
    row.result.set_total_return(each);
    writer->AppendEpisode(row);
  }
  if (cut)
    std::ofstream(RunDirectory(dir).episodes(), std::ios::app) << "9.5,act";
  if (!finished) return;
  RunSummary summary;
  summary.episodes = episodes;
  summary.final_performance = each;
  summary.final_window_episodes = 1;
  summary.finished = true;
  ASSERT_TRUE(writer->WriteSummary(summary).ok());
  BudgetReport budget;
  budget.processes.resize(1);
  budget.processes[0].name = "learner";
  ASSERT_TRUE(writer->WriteBudget(budget).ok());
}

TEST(ServedDirectoryTest, TellsRunsFromSweepsAndNamesWhatNeitherHas) {
  const std::string run = FreshDir("kind-run");
  WriteRun(run, 1, 1.0, false);
  EXPECT_EQ(*KindOfDirectory(run), ServedKind::kRun);
  const std::string sweep = FreshDir("kind-sweep");
  std::filesystem::create_directories(sweep);
  ASSERT_TRUE(WriteSweepConfig(sweep, OneNmcts()).ok());
  EXPECT_EQ(*KindOfDirectory(sweep), ServedKind::kSweep);
  const std::string neither = FreshDir("kind-neither");
  std::filesystem::create_directories(neither);
  absl::StatusOr<ServedKind> refused = KindOfDirectory(neither);
  ASSERT_FALSE(refused.ok());
  EXPECT_THAT(refused.status().message(),
              HasSubstr("neither a run directory (it has no config.json) nor "
                        "a sweep directory"));
  EXPECT_TRUE(absl::IsNotFound(KindOfDirectory(neither + "/none").status()));
}

TEST(ServedDirectoryTest, NothingOutsideTheRootResolves) {
  const std::string root = FreshDir("inside");
  std::filesystem::create_directories(root + "/runs/a");
  std::ofstream(root + "/runs/a/episodes.csv") << "x";
  std::filesystem::create_symlink("/etc", root + "/out");
  EXPECT_TRUE(ResolveInside(root, "runs/a/episodes.csv").ok());
  EXPECT_TRUE(ResolveInside(root, "").ok());
  for (const char* outside :
       {"../inside/runs", "runs/../../x", "/etc/passwd", "out/passwd", "out"}) {
    absl::StatusOr<std::string> resolved = ResolveInside(root, outside);
    EXPECT_TRUE(absl::IsPermissionDenied(resolved.status()))
        << outside << ": " << resolved.status();
  }
  EXPECT_TRUE(absl::IsNotFound(ResolveInside(root, "runs/b").status()));
}

TEST(RunPageDataTest, ALiveRunsHalfWrittenLineIsNoError) {
  const std::string run = FreshDir("live-run");
  WriteRun(run, 3, 7.0, /*finished=*/false, /*cut=*/true);
  const Json data = RunPageData(run);
  EXPECT_EQ(data["episodes"]["return"].size(), 3u);
  EXPECT_EQ(data["episodes"]["return"][2], 7.0);
  EXPECT_TRUE(data["errors"].empty()) << DumpJson(data["errors"]);
  EXPECT_TRUE(data["summary"].is_null());
  EXPECT_EQ(data["actors"][0]["episodes"], 3);
  EXPECT_DOUBLE_EQ(data["final_window_start_s"].get<double>(), 8.5);
}

TEST(SweepPageDataTest, RowsAndEveryRunsState) {
  const std::string sweep = FreshDir("sweep");
  SweepConfig spec;
  spec.n_mcts = {2, 8};
  spec.seeds = {1, 2};
  std::filesystem::create_directories(sweep);
  ASSERT_TRUE(WriteSweepConfig(sweep, spec).ok());
  const SweepDirectory directory(sweep);
  WriteRun(directory.Run("n2-s1"), 2, 10.0, true);
  WriteRun(directory.Run("n2-s2"), 2, 20.0, true);
  WriteRun(directory.Run("n8-s1"), 2, 40.0, true);
  absl::StatusOr<Json> data = SweepPageData(sweep);
  ASSERT_TRUE(data.ok()) << data.status();
  const Json& rows = (*data)["rows"];
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["n_mcts"], 2);
  EXPECT_DOUBLE_EQ(rows[0]["mean_final"].get<double>(), 15.0);
  EXPECT_DOUBLE_EQ(rows[0]["standard_error"].get<double>(), 5.0);
  EXPECT_TRUE(rows[1]["best"].get<bool>());
  EXPECT_THAT((*data)["results_table"].get<std::string>(), HasSubstr("| 8 "));
  const Json& runs = (*data)["runs"];
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0]["liveness"], "finished");
  EXPECT_EQ(runs[3]["name"], "n8-s2");
  EXPECT_EQ(runs[3]["liveness"], "not started");
  EXPECT_EQ(runs[3]["dir"], "runs/n8-s2");
}

TEST(SweepPageDataTest, OneCurvePerAxisValueEachWithItsBest) {
  const std::string sweep = FreshDir("grid-sweep");
  SweepConfig spec;
  spec.n_mcts = {2, 8};
  spec.seeds = {1};
  spec.grid = {{"learning_rate", {"0.001", "0.01"}}};
  std::filesystem::create_directories(sweep);
  ASSERT_TRUE(WriteSweepConfig(sweep, spec).ok());
  // 0.001 is best at n_mcts 8, 0.01 at 2.
  const std::vector<double> finals = {10.0, 30.0, 50.0, 20.0};
  const std::vector<SweepRun> grid = spec.Runs();
  ASSERT_EQ(grid.size(), finals.size());
  for (size_t i = 0; i < grid.size(); ++i) {
    WriteRun(SweepDirectory(sweep).Run(grid[i].Name()), 2, finals[i], true);
  }
  absl::StatusOr<Json> data = SweepPageData(sweep);
  ASSERT_TRUE(data.ok()) << data.status();
  const Json& rows = (*data)["rows"];
  ASSERT_EQ(rows.size(), 4u);
  std::vector<std::string> bests;
  for (const Json& row : rows) {
    if (row["best"].get<bool>()) {
      bests.push_back(
          absl::StrCat(row.at("axes").at("learning_rate").get<std::string>(),
                       " n", row["n_mcts"].get<int>()));
    }
  }
  EXPECT_THAT(bests, ::testing::ElementsAre("0.001 n8", "0.01 n2"));
  EXPECT_EQ((*data)["runs"][3].at("axes").at("learning_rate"), "0.01");
  EXPECT_EQ((*data)["runs"][3]["dir"], "runs/learning_rate=0.01_n8-s1");
}

class PageServerTest : public testing::Test {
 protected:
  void SetUp() override {
    sweep_ = FreshDir("served");
    std::filesystem::create_directories(sweep_);
    ASSERT_TRUE(WriteSweepConfig(sweep_, OneNmcts()).ok());
    WriteRun(SweepDirectory(sweep_).Run("n8-s1"), 4, 3.0, true);
    absl::StatusOr<std::unique_ptr<PageServer>> server =
        PageServer::Start(sweep_, ServedKind::kSweep, HttpBind{});
    ASSERT_TRUE(server.ok()) << server.status();
    server_ = *std::move(server);
    port_ = std::stoi(server_->url().substr(server_->url().rfind(':') + 1));
  }

  std::string sweep_;
  std::unique_ptr<PageServer> server_;
  int port_ = 0;
};

TEST_F(PageServerTest, ServesThePageItsDataAndTheSweepsFiles) {
  EXPECT_EQ(HttpGet(port_, "/").status, 200);
  EXPECT_EQ(HttpGet(port_, "/run/runs/n8-s1/").status, 200);
  const auto run = HttpGet(port_, "/api/run/runs/n8-s1");
  ASSERT_EQ(run.status, 200);
  EXPECT_EQ((*ParseJson(run.body))["episodes"]["return"].size(), 4u);
  EXPECT_THAT(run.headers, HasSubstr("no-store"));
  const auto sweep = HttpGet(port_, "/api/sweep");
  ASSERT_EQ(sweep.status, 200);
  EXPECT_EQ((*ParseJson(sweep.body))["runs"][0]["liveness"], "finished");
  const auto file = HttpGet(port_, "/files/sweep.json");
  EXPECT_EQ(file.status, 200);
  EXPECT_THAT(file.body, HasSubstr("n_mcts"));
  EXPECT_EQ(HttpGet(port_, "/api/root").body.find("\"kind\":\"sweep\""), 1u);
}

TEST_F(PageServerTest, PathsOutsideTheSweepAre404AndLogged) {
  testing::internal::CaptureStderr();
  for (const char* path :
       {"/files/../../../../etc/passwd", "/files/%2e%2e/%2e%2e/etc/passwd",
        "/files/runs/../../served/sweep.json", "/api/run/../../x",
        "/../../etc/passwd"}) {
    const auto got = HttpGet(port_, path);
    EXPECT_EQ(got.status, 404) << path;
    EXPECT_THAT(got.body, Not(HasSubstr("root:"))) << path;
  }
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_THAT(log, HasSubstr("serve: refused /files/../../../../etc/passwd"));
  EXPECT_THAT(log, HasSubstr("serve: refused /api/run/../../x"));
  // A path inside that names no run, and one that names nothing.
  EXPECT_EQ(HttpGet(port_, "/api/run/runs").status, 404);
  EXPECT_EQ(HttpGet(port_, "/files/none.csv").status, 404);
  EXPECT_EQ(HttpGet(port_, "/nowhere").status, 404);
}

}  // namespace
}  // namespace ponder
