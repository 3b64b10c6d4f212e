// The --slurm_* flags of `ponder sweep --emit=slurm` and `ponder run
// --emit=slurm`: what each job asks of Slurm (experiment/slurm_scripts.h).
// Defined once here because a flag name can only be defined once per binary.
//
//   Subcommand{..., .flags = {..., kSlurmFlags...}};
//   PONDER_ASSIGN_OR_RETURN(SlurmJobOptions job,
//                           SlurmJobFromFlags(/*default_cpus=*/2));
#ifndef PONDER_CLI_SLURM_FLAGS_H_
#define PONDER_CLI_SLURM_FLAGS_H_

#include <string_view>

#include "absl/status/statusor.h"
#include "experiment/slurm_scripts.h"

namespace ponder::cli {

inline constexpr std::string_view kSlurmFlags[] = {
    "slurm_partition", "slurm_time", "slurm_cpus_per_task", "slurm_mem_per_cpu",
    "slurm_sbatch"};

// The flags' job, `ponder` named by this binary's absolute path;
// --slurm_cpus_per_task=0 (its default) is `default_cpus`. Errors name the
// flag.
absl::StatusOr<SlurmJobOptions> SlurmJobFromFlags(int default_cpus);

}  // namespace ponder::cli

#endif  // PONDER_CLI_SLURM_FLAGS_H_
