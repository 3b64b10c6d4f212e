// The run directory written by RunWriter reads back through run_reader.h.
#include "rundir/run_writer.h"

#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "common/checksum.h"
#include "common/file_util.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "rundir/csv_rows.h"
#include "rundir/run_directory.h"
#include "rundir/run_reader.h"
#include "settings/experiment_settings.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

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
  (*writer)->AppendEpisode(episode);
  episode.time_s = 1.25;
  episode.episode = 1;
  (*writer)->AppendEpisode(episode);
  LearnerRow learner;
  learner.updates = 37;
  (*writer)->AppendLearner(learner);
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
  (*writer)->AppendEpisode(row);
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

EpisodeRow Episode(int64_t number) {
  EpisodeRow row;
  row.time_s = static_cast<double>(number);
  row.actor = "actor-0";
  row.episode = number;
  return row;
}

std::vector<int64_t> EpisodeNumbers(const std::string& dir) {
  std::vector<int64_t> numbers;
  for (const EpisodeRow& row :
       ReadEpisodes(dir).value_or(std::vector<EpisodeRow>())) {
    numbers.push_back(row.episode);
  }
  return numbers;
}

TEST(RunWriterTest, OnlyANewOrEmptyDirectoryGetsARun) {
  const std::string dir = FreshDir("foreign");
  std::filesystem::create_directories(dir + "/logs");
  std::ofstream(RunDirectory(dir).lock()) << "pid 1 on a-host\n";
  // What `ponder run` and the lock put there first is no run.
  ASSERT_TRUE(RunWriter::Create(dir, RunConfig()).ok());
  EXPECT_TRUE(
      absl::IsAlreadyExists(RunWriter::Create(dir, RunConfig()).status()));

  const std::string theirs = FreshDir("theirs");
  std::filesystem::create_directories(theirs);
  std::ofstream(theirs + "/notes.txt") << "mine\n";
  absl::StatusOr<std::unique_ptr<RunWriter>> refused =
      RunWriter::Create(theirs, RunConfig());
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(refused.status().message(), HasSubstr("it has notes.txt"));
  EXPECT_FALSE(std::filesystem::exists(RunDirectory(theirs).config()));
}

TEST(RunWriterTest, AReopenedRunKeepsTheRowsOfItsMarkAndRefusesAnotherRuns) {
  const std::string dir = FreshDir("reopen");
  RunConfig config;
  config.settings.n_mcts = 8;
  RunMark mark;
  {
    absl::StatusOr<std::unique_ptr<RunWriter>> writer =
        RunWriter::Create(dir, config);
    ASSERT_TRUE(writer.ok()) << writer.status();
    for (int64_t i = 0; i < 3; ++i) (*writer)->AppendEpisode(Episode(i));
    ASSERT_TRUE((*writer)->Flush().ok());
    mark = (*writer)->Mark();
    for (int64_t i = 3; i < 5; ++i) (*writer)->AppendEpisode(Episode(i));
  }
  EXPECT_NE(mark.run_id, 0u);
  EXPECT_EQ(mark.run_id, *ReadRunId(dir));
  EXPECT_EQ(mark.settings.at("n_mcts"), "8");
  EXPECT_EQ(mark.episodes.rows, 3);
  ASSERT_EQ(EpisodeNumbers(dir).size(), 5u);

  struct Case {
    std::string name;
    RunMark mark;
    std::string says;
  };
  std::vector<Case> cases = {{"run id", mark, "belongs to another run"},
                             {"setting", mark, "setting n_mcts is 8"},
                             {"rows", mark, "does not hold the 3 rows"},
                             {"too many rows", mark, "fewer than the 9 rows"}};
  cases[0].mark.run_id ^= 1;
  cases[1].mark.settings["n_mcts"] = "16";
  cases[2].mark.episodes.checksum ^= 1;
  cases[3].mark.episodes.rows = 9;
  const std::string csv = ReadFile(RunDirectory(dir).episodes()).value_or("");
  for (const Case& c : cases) {
    absl::StatusOr<std::unique_ptr<RunWriter>> refused =
        RunWriter::Reopen(dir, c.mark);
    ASSERT_FALSE(refused.ok()) << c.name;
    EXPECT_THAT(refused.status().message(), HasSubstr(c.says)) << c.name;
    EXPECT_EQ(ReadFile(RunDirectory(dir).episodes()).value_or(""), csv)
        << c.name << " touched episodes.csv";
  }

  absl::StatusOr<std::unique_ptr<RunWriter>> reopened =
      RunWriter::Reopen(dir, mark);
  ASSERT_TRUE(reopened.ok()) << reopened.status();
  EXPECT_EQ(EpisodeNumbers(dir), (std::vector<int64_t>{0, 1, 2}));
  (*reopened)->AppendEpisode(Episode(7));
  EXPECT_EQ(EpisodeNumbers(dir), (std::vector<int64_t>{0, 1, 2, 7}));
  // The mark goes on from the kept rows, as if they had never been cut.
  EXPECT_EQ((*reopened)->Mark().episodes.checksum,
            Checksum64(ReadFile(RunDirectory(dir).episodes()).value_or("")));
  reopened->reset();
  ASSERT_TRUE(RunWriter::Reopen(dir, std::nullopt).ok());
  EXPECT_TRUE(EpisodeNumbers(dir).empty());
}

TEST(RunWriterTest, LinksInTheRunDirectoryAreRefusedNeverFollowed) {
  const std::string dir = FreshDir("links");
  RunMark mark;
  {
    absl::StatusOr<std::unique_ptr<RunWriter>> writer =
        RunWriter::Create(dir, RunConfig());
    ASSERT_TRUE(writer.ok()) << writer.status();
    mark = (*writer)->Mark();
  }
  const RunDirectory run(dir);
  const std::string victim = FreshDir("victim");
  std::ofstream(victim) << "episode,return\n";
  std::filesystem::remove(run.episodes());
  std::filesystem::create_symlink(victim, run.episodes());
  absl::StatusOr<std::unique_ptr<RunWriter>> through_csv =
      RunWriter::Reopen(dir, mark);
  ASSERT_FALSE(through_csv.ok());
  EXPECT_THAT(through_csv.status().message(),
              HasSubstr(run.episodes() + " is a symbolic link"));
  EXPECT_FALSE(RunWriter::Reopen(dir, std::nullopt).ok());
  EXPECT_EQ(ReadFile(victim).value_or(""), "episode,return\n");

  std::filesystem::remove(run.episodes());
  std::filesystem::rename(run.checkpoints(), victim + ".d");
  std::filesystem::create_symlink(victim + ".d", run.checkpoints());
  absl::StatusOr<std::unique_ptr<RunWriter>> through_folder =
      RunWriter::Reopen(dir, std::nullopt);
  ASSERT_FALSE(through_folder.ok());
  EXPECT_THAT(through_folder.status().message(),
              HasSubstr(run.checkpoints() + " is a symbolic link"));
}

TEST(RunWriterTest, RowsThatCannotBeWrittenWaitAndAreWrittenLater) {
  const std::string dir = FreshDir("full");
  std::filesystem::create_directories(dir);
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=128k") != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs (needs root): "
                 << std::strerror(errno);
  }
  {
    absl::StatusOr<std::unique_ptr<RunWriter>> writer =
        RunWriter::Create(dir, RunConfig());
    ASSERT_TRUE(writer.ok()) << writer.status();
    (*writer)->AppendEpisode(Episode(0));
    // The disk fills up.
    const std::string filler = dir + "/filler";
    {
      std::ofstream out(filler);
      const std::string block(4096, 'x');
      while (out.write(block.data(), block.size()) && out.flush()) {
      }
    }
    // More than the page the file has begun can take.
    std::vector<int64_t> all = {0};
    for (int64_t i = 1; i <= 100; ++i) {
      EpisodeRow row = Episode(i);
      row.actor = std::string(100, 'a');
      (*writer)->AppendEpisode(row);
      all.push_back(i);
    }
    const int64_t waiting = (*writer)->unwritten_rows();
    EXPECT_GT(waiting, 0);
    const absl::Status full = (*writer)->Flush();
    EXPECT_TRUE(absl::IsUnavailable(full)) << full;
    EXPECT_THAT(full.message(), HasSubstr("No space left on device"));
    EXPECT_LT(ReadEpisodes(dir).value_or(std::vector<EpisodeRow>()).size(),
              all.size());
    // Room again: the rows that waited come first, in order.
    std::filesystem::remove(filler);
    (*writer)->AppendEpisode(Episode(101));
    all.push_back(101);
    EXPECT_EQ((*writer)->unwritten_rows(), 0);
    EXPECT_TRUE((*writer)->Flush().ok());
    EXPECT_EQ(EpisodeNumbers(dir), all);
    EXPECT_EQ((*writer)->Mark().episodes.checksum,
              Checksum64(ReadFile(RunDirectory(dir).episodes()).value_or("")));
  }
  ::umount2(dir.c_str(), MNT_DETACH);
}

}  // namespace
}  // namespace ponder
