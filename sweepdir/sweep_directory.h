// Names every file and folder of a sweep directory (docs/sweep_directory.md),
// so the sweep that lays one out, the commands that read it and the figures
// never spell a name twice. Python scripts take the same names from
// plot/sweep_files.py.
//
//   SweepDirectory sweep("sweeps/cartpole");
//   std::string spec = sweep.spec();               // sweeps/.../sweep.json
//   std::string run = sweep.Run("n8-s1");          // .../runs/n8-s1
//   std::string column = SweepDirectory::RunFolder("n8-s1");  // runs/n8-s1
#ifndef PONDER_SWEEPDIR_SWEEP_DIRECTORY_H_
#define PONDER_SWEEPDIR_SWEEP_DIRECTORY_H_

#include <string>
#include <string_view>

namespace ponder {

// The names inside a sweep directory, for messages that name a file without
// its directory.
inline constexpr char kSweepConfigFile[] = "sweep.json";
inline constexpr char kSweepCsvFile[] = "sweep.csv";
inline constexpr char kResultsFile[] = "results.md";
inline constexpr char kSweepLockFile[] = "sweep.lock";
// What marks a directory of `ponder compare`'s tables: the sweeps they
// combine.
inline constexpr char kCompareSourcesFile[] = "compare.json";
// The Jobs' manifests, which the kustomizations beside them name.
inline constexpr char kSweepJobFile[] = "sweep-job.yaml";
inline constexpr char kAggregateJobFile[] = "aggregate-job.yaml";
// The Slurm scripts, in the folder slurm().
inline constexpr char kSlurmArrayFile[] = "array.sbatch";
inline constexpr char kSlurmAggregateFile[] = "aggregate.sbatch";
inline constexpr char kSlurmSubmitFile[] = "submit.sh";

class SweepDirectory {
 public:
  explicit SweepDirectory(std::string dir) : dir_(std::move(dir)) {}

  const std::string& dir() const { return dir_; }
  // What the sweep is: its grid and shared settings (sweep_config_file.h).
  std::string spec() const { return Path(kSweepConfigFile); }
  // A process's draft of sweep.json, linked into place only if there is none.
  std::string SpecDraft(const std::string& host, int pid) const;
  // The whole sweep's lock and the folder of the one-run locks
  // (sweep_lock.h).
  std::string lock() const { return Path(kSweepLockFile); }
  std::string run_locks() const { return Path(kRunLocks); }
  std::string RunLock(const std::string& run) const {
    return run_locks() + "/" + run + ".lock";
  }
  // Every run's own run directory (rundir/run_directory.h).
  std::string runs() const { return Path(kRuns); }
  std::string Run(const std::string& run) const { return Path(RunFolder(run)); }
  // The run's folder relative to the sweep directory: sweep.csv's `dir`.
  static std::string RunFolder(const std::string& run) {
    return std::string(kRuns) + "/" + run;
  }
  // The output of each run's `ponder run`, and of the figure script.
  std::string logs() const { return Path("logs"); }
  std::string RunLog(const std::string& run) const {
    return logs() + "/" + run + ".log";
  }
  std::string plot_log() const { return logs() + "/plot.log"; }
  // The tables (sweep_tables.h).
  std::string sweep_csv() const { return Path(kSweepCsvFile); }
  std::string results() const { return Path(kResultsFile); }
  // In a directory of `ponder compare` instead of sweep.json: the sweep
  // directories its tables combine.
  std::string compare_sources() const { return Path(kCompareSourcesFile); }
  // The figures, the script that drew them with the modules it imports, and
  // the data computed for them (experiment/figures.h).
  std::string figures() const { return Path("figures"); }
  std::string FigureScript(const std::string& file) const {
    return figures() + "/" + file;
  }
  std::string figure_data() const { return figures() + "/data"; }
  std::string FigureData(const std::string& file) const {
    return figure_data() + "/" + file;
  }
  std::string entropy_index() const { return FigureData("entropy_index.csv"); }
  // The names in figures/data/ of a checkpoint's policy-entropy grid and of
  // the states kept beside it: run (n_mcts, seed), `seconds` into its budget.
  static std::string EntropyGridFile(int n_mcts, int seed, double seconds);
  static std::string StatesFile(int n_mcts, int seed, double seconds);
  // The Kubernetes manifests of `ponder sweep --emit=k8s`
  // (experiment/sweep_manifests.h): the runs' kustomization and Job, and in
  // aggregate/ the aggregation's.
  std::string kustomization() const { return Path(kKustomization); }
  std::string sweep_job() const { return Path(kSweepJobFile); }
  std::string aggregate() const { return Path(kAggregate); }
  std::string aggregate_kustomization() const {
    return aggregate() + "/" + kKustomization;
  }
  std::string aggregate_job() const {
    return aggregate() + "/" + kAggregateJobFile;
  }

  // The Slurm scripts of `ponder sweep --emit=slurm`
  // (experiment/slurm_scripts.h) and the folder of their tasks' output.
  std::string slurm() const { return Path(kSlurm); }
  std::string slurm_array() const { return slurm() + "/" + kSlurmArrayFile; }
  std::string slurm_aggregate() const {
    return slurm() + "/" + kSlurmAggregateFile;
  }
  std::string slurm_submit() const { return slurm() + "/" + kSlurmSubmitFile; }
  std::string slurm_logs() const { return slurm() + "/logs"; }

  // Whether `name`, an entry of a sweep directory, is one that sweeps leave
  // before sweep.json exists: the locks, and drafts of sweep.json being
  // written right now.
  static bool LeftBeforeSpec(std::string_view name);

 private:
  static constexpr char kRuns[] = "runs";
  static constexpr char kRunLocks[] = "locks";
  static constexpr char kAggregate[] = "aggregate";
  static constexpr char kKustomization[] = "kustomization.yaml";
  static constexpr char kSlurm[] = "slurm";

  std::string Path(const std::string& name) const { return dir_ + "/" + name; }

  std::string dir_;
};

}  // namespace ponder

#endif  // PONDER_SWEEPDIR_SWEEP_DIRECTORY_H_
