// --emit, shared by `ponder sweep` (k8s, slurm) and `ponder run` (slurm):
// write what runs the experiment on a cluster instead of running it. Defined
// once here because a flag name can only be defined once per binary.
#ifndef PONDER_CLI_EMIT_FLAG_H_
#define PONDER_CLI_EMIT_FLAG_H_

#include <string>

#include "absl/flags/declare.h"

ABSL_DECLARE_FLAG(std::string, emit);

#endif  // PONDER_CLI_EMIT_FLAG_H_
