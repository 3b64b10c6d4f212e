#include "cli/emit_flag.h"

#include "absl/flags/flag.h"

ABSL_FLAG(std::string, emit, "",
          "Run nothing; write what runs it on a cluster into --out. sweep: "
          "k8s (Kubernetes manifests: an Indexed Job, one pod per run, and "
          "the aggregation Job; deploy/README.md) or slurm (a job array, one "
          "task per run, the aggregation job and submit.sh). run: slurm (one "
          "job, the learner and its actors as its tasks). README.md, "
          "\"Scaling out\".");
