#include "cli/slurm_flags.h"

#include <filesystem>
#include <string>
#include <system_error>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "cli/flag_values.h"
#include "common/status_macros.h"

ABSL_FLAG(std::string, slurm_partition, "",
          "--emit=slurm: the partition (#SBATCH --partition); empty: the "
          "cluster's default.");
ABSL_FLAG(std::string, slurm_time, "",
          "--emit=slurm: each job's time limit in Slurm's syntax (e.g. "
          "2:00:00); empty: the partition's.");
ABSL_FLAG(int, slurm_cpus_per_task, 0,
          "--emit=slurm: CPUs per task; 0: a sweep's run gets its learner "
          "and actors one each, a run's learner and each actor one.");
ABSL_FLAG(std::string, slurm_mem_per_cpu, "1G",
          "--emit=slurm: memory per CPU (#SBATCH --mem-per-cpu).");
ABSL_FLAG(std::string, slurm_sbatch, "",
          "--emit=slurm: one more #SBATCH option, e.g. --slurm_sbatch="
          "--account=lab; repeat the flag for more.");

namespace ponder::cli {

absl::StatusOr<SlurmJobOptions> SlurmJobFromFlags(int default_cpus) {
  SlurmJobOptions job;
  std::error_code error;
  job.ponder = std::filesystem::read_symlink("/proc/self/exe", error).string();
  if (error) {
    return absl::InternalError(
        absl::StrCat("cannot find this binary's path for the Slurm scripts: ",
                     error.message()));
  }
  job.partition = absl::GetFlag(FLAGS_slurm_partition);
  job.time_limit = absl::GetFlag(FLAGS_slurm_time);
  job.cpus_per_task = absl::GetFlag(FLAGS_slurm_cpus_per_task);
  if (job.cpus_per_task == 0) job.cpus_per_task = default_cpus;
  job.mem_per_cpu = absl::GetFlag(FLAGS_slurm_mem_per_cpu);
  job.sbatch = FlagValues("slurm_sbatch");
  PONDER_RETURN_IF_ERROR(CheckSlurmJobOptions(job));
  return job;
}

}  // namespace ponder::cli
