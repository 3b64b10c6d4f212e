// The Slurm batch scripts of `ponder sweep --emit=slurm` and `ponder run
// --emit=slurm` (README.md, "Scaling out"): a sweep as a job array, one task
// per run, with its aggregation after it; one run as one job whose first task
// is the learner and whose other tasks are its actors.
//
//   SweepSlurmOptions sweep{.spec = spec, .sweep_dir = "/shared/sweeps/cp"};
//   sweep.job.ponder = "/shared/ponder/build/cli/ponder";
//   PONDER_RETURN_IF_ERROR(WriteSweepSlurmScripts(sweep));
//   // then, on a login node: sh /shared/sweeps/cp/slurm/submit.sh
//
// The sweep's files (named by sweepdir/sweep_directory.h) are
// DIR/slurm/array.sbatch, whose task I runs `ponder sweep --only_index=env`
// (the index from SLURM_ARRAY_TASK_ID) with the sweep's grid and settings
// (experiment/sweep_manifests.h: IndexRunArgs), i.e. run I of the grid order;
// DIR/slurm/aggregate.sbatch, `ponder sweep --aggregate=DIR --allow_missing`;
// and DIR/slurm/submit.sh, which submits the array over the runs not yet
// finished (`ponder sweep --unfinished=DIR`) and the aggregation with the
// dependency afterany (afterok would leave it pending for ever once one task
// failed), and prints both job ids. Task output lands in DIR/slurm/logs/.
//
// The run's file (named by rundir/run_directory.h) is RUN/slurm/run.sbatch:
// 1 + actors tasks anywhere in the allocation. The job makes CURVE keys in
// RUN/slurm/keys/, then srun starts the tasks: task 0 the learner, bound to
// every interface at a port the system picks, writing its host and then its
// endpoint into the run directory; the others actors that wait for both and
// connect there. So RUN must be on storage every node of the allocation sees.
// An actor that fails never stops the run (as in `ponder run`); a learner
// that fails stops every task; the job's exit status is the learner's.
//
// Every script names `ponder` by `job.ponder`, an absolute path every node
// must reach (edit the `ponder=` line to move it).
#ifndef PONDER_EXPERIMENT_SLURM_SCRIPTS_H_
#define PONDER_EXPERIMENT_SLURM_SCRIPTS_H_

#include <cstddef>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "settings/experiment_config.h"
#include "sweepdir/sweep_records.h"

namespace ponder {

// What every job asks of Slurm, as #SBATCH lines.
struct SlurmJobOptions {
  std::string ponder;      // required: the binary, an absolute path
  std::string partition;   // empty: the cluster's default
  std::string time_limit;  // --time, in Slurm's syntax; empty: its default
  int cpus_per_task = 1;
  std::string mem_per_cpu = "1G";  // --mem-per-cpu
  // Further options, one #SBATCH line each (e.g. "--account=lab").
  std::vector<std::string> sbatch;
};

// OK if every option fits one #SBATCH line (no whitespace in the values
// Slurm reads as one word, no line breaks); otherwise InvalidArgument
// naming the flag (--slurm_...).
absl::Status CheckSlurmJobOptions(const SlurmJobOptions& job);

struct SweepSlurmOptions {
  SweepConfig spec;       // required: the grid and its settings
  std::string sweep_dir;  // required: absolute, on shared storage
  int throttle = 0;       // tasks at a time (the array's %N); 0: no limit
  bool plot = true;       // the aggregation makes the figures too
  SlurmJobOptions job;
};

// Writes the sweep's three scripts (submit.sh executable) and makes the
// folder of the tasks' output, replacing earlier ones.
absl::Status WriteSweepSlurmScripts(const SweepSlurmOptions& options);

struct RunSlurmOptions {
  ExperimentConfig config;  // required, validated: its actors are the tasks
  std::string run_dir;      // required: absolute, on shared storage
  SlurmJobOptions job;
};

// Writes the run's job script, replacing an earlier one.
absl::Status WriteRunSlurmScript(const RunSlurmOptions& options);

// Indexes as Slurm's --array takes them: {0, 1, 2, 5, 7, 8} -> "0-2,5,7-8";
// `indexes` ascending.
std::string SlurmArrayIndexes(const std::vector<size_t>& indexes);

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_SLURM_SCRIPTS_H_
