// The run directory written by RunWriter reads back through run_reader.h.
#include "rundir/run_writer.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "gtest/gtest.h"
#include "rundir/csv_rows.h"
#include "rundir/run_directory.h"
#include "rundir/run_reader.h"
#include "settings/experiment_settings.h"

namespace ponder {
namespace {

std::string FreshDir(const std::string& name) {
  const std::string dir = testing::TempDir() + "/" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(RunWriterTest, EveryRecordReadsBack) {
  const std::string dir = FreshDir("run");
  ExperimentConfig settings;
  settings.seed = (uint64_t{1} << 63) + 1;
  settings.budget_seconds = 0.1;
  RunConfig config;
  config.settings = settings;
  absl::StatusOr<std::unique_ptr<RunWriter>> writer =
      RunWriter::Create(dir, config);
  ASSERT_TRUE(writer.ok()) << writer.status();

  EpisodeRow episode;
  episode.time_s = 0.5;
  episode.actor = "actor-0";
  episode.result.set_total_return(21.0);
  episode.result.set_length(21);
  ASSERT_TRUE((*writer)->AppendEpisode(episode).ok());
  episode.time_s = 1.25;
  episode.episode = 1;
  ASSERT_TRUE((*writer)->AppendEpisode(episode).ok());
  LearnerRow learner;
  learner.updates = 37;
  ASSERT_TRUE((*writer)->AppendLearner(learner).ok());
  RunProgress progress;
  progress.state = proto::RUN_STATE_RUNNING;
  progress.episodes = 2;
  progress.pid = 1;  // the writer puts its own heartbeat in
  const double before = absl::ToDoubleSeconds(absl::Now() - absl::UnixEpoch());
  ASSERT_TRUE((*writer)->WriteProgress(progress).ok());
  RunSummary summary;
  summary.episodes = 2;
  summary.finished = true;
  ASSERT_TRUE((*writer)->WriteSummary(summary).ok());
  BudgetReport budget;
  budget.processes.resize(2);
  budget.processes[1].name = "actor-0";
  ASSERT_TRUE((*writer)->WriteBudget(budget).ok());
  ASSERT_TRUE((*writer)->WriteEndpoint("tcp://127.0.0.1:40001").ok());

  absl::StatusOr<std::vector<EpisodeRow>> episodes = ReadEpisodes(dir);
  ASSERT_TRUE(episodes.ok()) << episodes.status();
  ASSERT_EQ(episodes->size(), 2u);
  EXPECT_EQ((*episodes)[1].time_s, 1.25);
  EXPECT_EQ((*episodes)[1].result.total_return(), 21.0);
  absl::StatusOr<std::vector<LearnerRow>> learners = ReadLearnerRows(dir);
  ASSERT_TRUE(learners.ok());
  ASSERT_EQ(learners->size(), 1u);
  EXPECT_EQ((*learners)[0].updates, 37);
  absl::StatusOr<RunProgress> progress_back = ReadRunProgress(dir);
  ASSERT_TRUE(progress_back.ok());
  EXPECT_EQ(progress_back->state, proto::RUN_STATE_RUNNING);
  EXPECT_EQ(progress_back->pid, getpid());
  EXPECT_EQ(progress_back->host, ThisHost());
  EXPECT_GE(progress_back->heartbeat_unix_s, before);
  EXPECT_TRUE(RunFinished(dir));
  absl::StatusOr<BudgetReport> budget_back = ReadBudgetReport(dir);
  ASSERT_TRUE(budget_back.ok()) << budget_back.status();
  EXPECT_EQ(budget_back->processes[1].name, "actor-0");
  absl::StatusOr<std::string> endpoint = ReadEndpoint(dir);
  ASSERT_TRUE(endpoint.ok());
  EXPECT_EQ(*endpoint, "tcp://127.0.0.1:40001");

  absl::StatusOr<ExperimentConfig> settings_back = ReadRunConfig(dir);
  ASSERT_TRUE(settings_back.ok()) << settings_back.status();
  EXPECT_EQ(*settings_back, settings);

  // config.json keeps a 64-bit seed exactly.
  std::ifstream in(RunDirectory(dir).config());
  std::string text((std::istreambuf_iterator<char>(in)),
                   std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("9223372036854775809"), std::string::npos) << text;
}

TEST(RunWriterTest, MissingAndMalformedFilesAreNamed) {
  const std::string dir = FreshDir("empty");
  std::filesystem::create_directories(dir);
  absl::StatusOr<RunSummary> missing = ReadRunSummary(dir);
  EXPECT_TRUE(absl::IsNotFound(missing.status())) << missing.status();
  EXPECT_FALSE(RunFinished(dir));
  std::ofstream(RunDirectory(dir).summary()) << "{\"env\": 3}";
  absl::StatusOr<RunSummary> malformed = ReadRunSummary(dir);
  ASSERT_FALSE(malformed.ok());
  EXPECT_NE(malformed.status().message().find("summary.json"),
            std::string::npos);
  EXPECT_NE(malformed.status().message().find("env"), std::string::npos);
  std::ofstream(RunDirectory(dir).config()) << "{\"settings\": {}}";
  absl::StatusOr<ExperimentConfig> config = ReadRunConfig(dir);
  ASSERT_FALSE(config.ok());
  EXPECT_NE(config.status().message().find("config.json: missing key 'env'"),
            std::string::npos)
      << config.status();
}

// A reader of a live run sees the complete rows, never an error for the
// line the learner is writing.
TEST(RunWriterTest, RowsSoFarLeaveOutAHalfWrittenLastLine) {
  const std::string dir = FreshDir("live");
  std::filesystem::create_directories(dir);
  const std::string episodes = RunDirectory(dir).episodes();
  std::ofstream(episodes) << "time_s,act";
  absl::StatusOr<std::vector<EpisodeRow>> none = ReadEpisodesSoFar(dir);
  ASSERT_TRUE(none.ok()) << none.status();
  EXPECT_TRUE(none->empty());

  RunConfig config;
  config.settings.budget_seconds = 1.0;
  std::filesystem::remove_all(dir);
  absl::StatusOr<std::unique_ptr<RunWriter>> writer =
      RunWriter::Create(dir, config);
  ASSERT_TRUE(writer.ok()) << writer.status();
  EpisodeRow row;
  row.actor = "actor-0";
  row.result.set_total_return(9.0);
  ASSERT_TRUE((*writer)->AppendEpisode(row).ok());
  const std::string whole = FormatRow(row);
  std::ofstream(episodes, std::ios::app) << whole.substr(0, whole.size() / 2);
  EXPECT_FALSE(ReadEpisodes(dir).ok());
  absl::StatusOr<std::vector<EpisodeRow>> so_far = ReadEpisodesSoFar(dir);
  ASSERT_TRUE(so_far.ok()) << so_far.status();
  ASSERT_EQ(so_far->size(), 1u);
  EXPECT_EQ((*so_far)[0].result.total_return(), 9.0);

  std::ofstream(RunDirectory(dir).learner(), std::ios::app) << "0.5,3";
  absl::StatusOr<std::vector<LearnerRow>> learner = ReadLearnerRowsSoFar(dir);
  ASSERT_TRUE(learner.ok()) << learner.status();
  EXPECT_TRUE(learner->empty());
  // A complete but malformed line is still an error.
  std::ofstream(episodes, std::ios::app) << "\n";
  EXPECT_FALSE(ReadEpisodesSoFar(dir).ok());
}

TEST(RunWriterTest, CheckpointsAreListedByTimeWithTheirStates) {
  const std::string dir = FreshDir("checkpoints");
  const RunDirectory run(dir);
  std::filesystem::create_directories(run.checkpoints());
  for (int64_t seconds : {100, 20, 5}) {
    std::ofstream(run.IntermediateCheckpoint(seconds).path) << "x";
  }
  std::ofstream(run.checkpoints() + "/notes.txt") << "x";
  const std::vector<CheckpointFile> found = run.ListCheckpoints();
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].seconds, 5);
  EXPECT_EQ(found[2].seconds, 100);
  EXPECT_EQ(found[2].path, run.IntermediateCheckpoint(100).path);
  EXPECT_EQ(found[2].states_path, run.checkpoints() + "/t100.states.csv");
}

TEST(RunWriterTest, StatesAreOneObservationPerLine) {
  const std::string dir = FreshDir("states");
  absl::StatusOr<std::unique_ptr<RunWriter>> writer =
      RunWriter::Create(dir, RunConfig());
  ASSERT_TRUE(writer.ok());
  Sample a{{0.5f, -1.0f}, {1.0f}, 0.0f};
  Sample b{{2.0f, 0.25f}, {1.0f}, 0.0f};
  const std::string path = (*writer)->directory().checkpoints() + "/s.csv";
  ASSERT_TRUE((*writer)->WriteStates(path, {&a, &b}).ok());
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)),
                   std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "o0,o1\n0.5,-1\n2,0.25\n");
}

}  // namespace
}  // namespace ponder
