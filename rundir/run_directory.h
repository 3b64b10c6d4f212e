// Names every file of a run directory (docs/run_directory.md), so the
// learner that writes one and the commands that read it never spell a name
// twice.
//
//   RunDirectory run("runs/cartpole-8");
//   std::string summary = run.summary();             // runs/.../summary.json
//   std::string at_30s = run.IntermediateCheckpoint(30);
//   for (const CheckpointFile& c : run.ListCheckpoints()) { ... }
#ifndef PONDER_RUNDIR_RUN_DIRECTORY_H_
#define PONDER_RUNDIR_RUN_DIRECTORY_H_

#include <cstdint>
#include <string>
#include <vector>

namespace ponder {

// An intermediate checkpoint and the states file kept beside it.
struct CheckpointFile {
  double seconds = 0.0;     // into the budget
  std::string path;         // checkpoints/t<seconds>.bin
  std::string states_path;  // checkpoints/t<seconds>.states.csv
};

class RunDirectory {
 public:
  explicit RunDirectory(std::string dir) : dir_(std::move(dir)) {}

  const std::string& dir() const { return dir_; }
  std::string config() const { return Path("config.json"); }
  std::string progress() const { return Path("progress.json"); }
  std::string episodes() const { return Path("episodes.csv"); }
  std::string learner() const { return Path("learner.csv"); }
  std::string budget() const { return Path("budget.json"); }
  // budget.json's report as of the newest progress.json, while the run goes
  // on (a live page's "where the time went").
  std::string budget_so_far() const { return Path("budget_so_far.json"); }
  std::string summary() const { return Path("summary.json"); }
  // Held by the run's learner for its whole life (rundir/run_lock.h).
  std::string lock() const { return Path("learner.lock"); }
  // The endpoint the learner bound, for a launcher that let it pick a port.
  std::string endpoint() const { return Path("endpoint"); }
  // `ponder run --emit=slurm` (experiment/slurm_scripts.h): the job script
  // and its output (%j: the job id), the CURVE keys the job makes, the host
  // the learner's task runs on (for the actors) and its exit status (the
  // job's).
  std::string slurm() const { return Path("slurm"); }
  std::string slurm_job() const { return Path("slurm/run.sbatch"); }
  std::string slurm_job_output() const { return Path("slurm/job-%j.out"); }
  std::string slurm_keys() const { return Path("slurm/keys"); }
  std::string slurm_learner_host() const { return Path("slurm/learner-host"); }
  std::string slurm_learner_exit() const { return Path("slurm/learner-exit"); }
  // The network at the end of the run.
  std::string final_checkpoint() const { return Path("checkpoint.bin"); }
  std::string checkpoints() const { return Path("checkpoints"); }
  std::string logs() const { return Path("logs"); }
  std::string log(const std::string& process) const {
    return Path("logs/" + process + ".log");
  }

  // `ponder eval`'s (agent/evaluation_files.h), in the run directory or
  // its --out: a row per episode; with an environment's diagnostics a row
  // per state; for RaceCar the figure of the paths (.png and .svg).
  std::string eval_csv() const { return Path("eval.csv"); }
  std::string eval_steps() const { return Path("eval_steps.csv"); }
  std::string eval_paths_figure() const { return Path("eval_paths"); }
  // `ponder diagnose`'s default --out (agent/diagnosis_files.h): a row per
  // step of its episodes; its summary goes beside it as diagnostics.md.
  std::string diagnostics_csv() const { return Path("diagnostics.csv"); }

  // Where a resumed run continues (learner/resume_point.h): the session's
  // state, naming the training state written with it.
  std::string resume_state() const { return Path("checkpoints/resume.pb"); }
  std::string ResumeTraining(int64_t number) const;

  // checkpoints/t<seconds>.bin and the states file beside it.
  CheckpointFile IntermediateCheckpoint(int64_t seconds) const;
  // The intermediate checkpoints present, by time into the budget.
  std::vector<CheckpointFile> ListCheckpoints() const;

 private:
  std::string Path(const std::string& name) const { return dir_ + "/" + name; }

  std::string dir_;
};

}  // namespace ponder

#endif  // PONDER_RUNDIR_RUN_DIRECTORY_H_
