// The Slurm scripts as written: what they ask of Slurm, what their tasks
// run, and that bash reads them. Submitting them to a real cluster is
// tests/e2e/slurm/'s.
#include "experiment/slurm_scripts.h"

#include <filesystem>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/file_util.h"
#include "experiment/child_process.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "rundir/run_directory.h"
#include "sweepdir/sweep_directory.h"

namespace ponder {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

std::string FreshDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// bash's verdict on `script` without running it.
int BashSyntaxCheck(const std::string& script) {
  absl::StatusOr<ChildProcess> bash =
      ChildProcess::Spawn({.argv = {"/bin/bash", "-n", script},
                           .log_path = script + ".check.log",
                           .name = "bash"});
  return bash.ok() ? bash->WaitFor(60.0).value_or(-1) : -1;
}

SlurmJobOptions Job() {
  return {.ponder = "/opt/ponder/bin/ponder",
          .partition = "short",
          .time_limit = "1:00:00",
          .cpus_per_task = 2,
          .mem_per_cpu = "512M",
          .sbatch = {"--account=lab", "--qos=low"}};
}

TEST(SlurmArrayIndexesTest, RunsOfIndexesBecomeRanges) {
  EXPECT_EQ(SlurmArrayIndexes({0, 1, 2, 5, 7, 8}), "0-2,5,7-8");
  EXPECT_EQ(SlurmArrayIndexes({3}), "3");
  EXPECT_EQ(SlurmArrayIndexes({}), "");
}

TEST(SweepSlurmScriptsTest, TheArrayRunsEachIndexAndTheAggregationWaits) {
  const std::string dir = FreshDir("slurm_sweep_scripts");
  SweepSlurmOptions options{
      .spec = {.n_mcts = {1, 4},
               .seeds = {1, 2, 3},
               .grid = {{"cost_profile", {"my profile.json"}}},
               .settings = {{"env", "cartpole"}}},
      .sweep_dir = dir,
      .throttle = 2,
      .plot = false,
      .job = Job()};
  ASSERT_TRUE(WriteSweepSlurmScripts(options).ok());
  const SweepDirectory sweep(dir);
  const std::string array = *ReadFile(sweep.slurm_array());
  EXPECT_THAT(array, HasSubstr("\n#SBATCH --array=0-5%2\n"));
  EXPECT_THAT(array, HasSubstr(absl::StrCat("\n#SBATCH --output=", dir,
                                            "/slurm/logs/array-%A_%a.out\n")));
  for (const char* line :
       {"--cpus-per-task=2", "--mem-per-cpu=512M", "--partition=short",
        "--time=1:00:00", "--account=lab", "--qos=low"}) {
    EXPECT_THAT(array, HasSubstr(absl::StrCat("\n#SBATCH ", line, "\n")));
  }
  EXPECT_THAT(array, HasSubstr(absl::StrCat(
                         "\nexec \"$ponder\" sweep --only_index=env --out=",
                         dir, " --noplot --n_mcts=1,4 --seeds=3 ",
                         "'--grid=cost_profile=my profile.json' "
                         "--env=cartpole\n")));
  const std::string aggregate = *ReadFile(sweep.slurm_aggregate());
  EXPECT_THAT(aggregate,
              HasSubstr(absl::StrCat("sweep --aggregate=", dir,
                                     " --allow_missing --noplot\n")));
  EXPECT_THAT(aggregate, HasSubstr("\n#SBATCH --cpus-per-task=1\n"));
  const std::string submit = *ReadFile(sweep.slurm_submit());
  EXPECT_THAT(submit, HasSubstr("sweep --unfinished=\"$sweep\""));
  EXPECT_THAT(submit, HasSubstr("--array=\"$indexes%2\""));
  EXPECT_THAT(submit, HasSubstr("--dependency=afterany:$array"));
  EXPECT_THAT(submit, Not(HasSubstr("afterok")));
  EXPECT_NE(
      fs::status(sweep.slurm_submit()).permissions() & fs::perms::owner_exec,
      fs::perms::none);
  EXPECT_TRUE(fs::is_directory(sweep.slurm_logs()));
  for (const std::string& script :
       {sweep.slurm_array(), sweep.slurm_aggregate(), sweep.slurm_submit()}) {
    EXPECT_EQ(BashSyntaxCheck(script), 0) << script;
  }
}

TEST(RunSlurmScriptTest, OneTaskForTheLearnerAndOneForEachActor) {
  const std::string dir = FreshDir("slurm_run_script");
  ExperimentConfig config;
  config.actors = 3;
  config.n_mcts = 8;
  SlurmJobOptions job = Job();
  job.cpus_per_task = 1;
  ASSERT_TRUE(
      WriteRunSlurmScript({.config = config, .run_dir = dir, .job = job}).ok());
  const RunDirectory run(dir);
  const std::string script = *ReadFile(run.slurm_job());
  EXPECT_THAT(script, HasSubstr("\n#SBATCH --ntasks=4\n"));
  EXPECT_THAT(script, HasSubstr("\n#SBATCH --cpus-per-task=1\n"));
  EXPECT_THAT(script, HasSubstr(" --n_mcts=8 "));
  EXPECT_THAT(script, HasSubstr(" --actors=3 "));
  EXPECT_THAT(script, HasSubstr(absl::StrCat("srun --kill-on-bad-exit=1 bash ",
                                             run.slurm_job(), " task\n")));
  EXPECT_THAT(script, HasSubstr("learner --bind='tcp://*:*'"));
  EXPECT_EQ(BashSyntaxCheck(run.slurm_job()), 0);
}

TEST(SlurmJobOptionsTest, EachOptionMustFitItsLine) {
  EXPECT_TRUE(CheckSlurmJobOptions(Job()).ok());
  SlurmJobOptions job = Job();
  job.ponder = "build/cli/ponder";
  EXPECT_THAT(CheckSlurmJobOptions(job).message(), HasSubstr("absolute path"));
  job = Job();
  job.partition = "a b";
  EXPECT_THAT(CheckSlurmJobOptions(job).message(),
              HasSubstr("--slurm_partition must be one word"));
  job = Job();
  job.sbatch = {"--account=lab\n#SBATCH --x"};
  EXPECT_THAT(CheckSlurmJobOptions(job).message(),
              HasSubstr("--slurm_sbatch must be one sbatch option"));
  job = Job();
  job.cpus_per_task = 0;
  EXPECT_THAT(CheckSlurmJobOptions(job).message(),
              HasSubstr("--slurm_cpus_per_task must be at least 1"));
}

}  // namespace
}  // namespace ponder
