// The Kubernetes objects that fan a sweep out over a cluster, one pod per
// run: `ponder sweep --emit=k8s --out=DIR` writes them (deploy/README.md,
// "A sweep over Kubernetes").
//
//   SweepManifestOptions options;
//   options.spec = spec;  // the grid, also written to the sweep's spec
//   options.parallelism = 8;
//   PONDER_RETURN_IF_ERROR(WriteSweepManifests("k8s/cartpole", options));
//
// Its files are named by sweepdir/sweep_directory.h. DIR/kustomization.yaml
// renders sweep-job.yaml: the claim `sweep` (a volume
// every pod mounts at the sweep directory, so ReadWriteMany) and an Indexed
// Job `sweep` with one completion index per run of the grid; pod I runs
// `ponder sweep --only_index=env` (the index from JOB_COMPLETION_INDEX) with
// the sweep's flags, i.e. run I of the grid order (sweep_config.h).
// DIR/aggregate/ renders the Job `sweep-aggregate` that runs `ponder sweep
// --aggregate` on the claim once the runs are done, and keeps its pod up
// for `kubectl cp`. Both kustomizations name the image `ponder`, rewritten by
// their `images:` entry as in deploy/kustomization.yaml.
#ifndef PONDER_EXPERIMENT_SWEEP_MANIFESTS_H_
#define PONDER_EXPERIMENT_SWEEP_MANIFESTS_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "sweepdir/sweep_records.h"

namespace ponder {

struct SweepManifestOptions {
  SweepConfig spec;      // required: the grid and its settings
  int parallelism = 1;   // pods at a time, >= 1
  int cpus_per_run = 1;  // CPUs a pod requests: its learner and actors
  // Where every pod mounts the claim: the sweep directory.
  std::string sweep_dir = "/sweep";
};

// `ponder`'s arguments in the pod of any index: the sweep of `spec` in
// `sweep_dir`, its run chosen by JOB_COMPLETION_INDEX.
std::vector<std::string> IndexRunArgs(const SweepConfig& spec,
                                      const std::string& sweep_dir);

// Writes the files above into `dir` (which exists), replacing earlier ones.
absl::Status WriteSweepManifests(const std::string& dir,
                                 const SweepManifestOptions& options);

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_SWEEP_MANIFESTS_H_
