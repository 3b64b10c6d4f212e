// --resume, shared by `ponder learner` (continue the run directory --out
// from its config.json and last checkpoint) and `ponder run` (start that
// learner and the actors). Defined once here because a flag name can only be
// defined once per binary.
#ifndef PONDER_CLI_RESUME_FLAG_H_
#define PONDER_CLI_RESUME_FLAG_H_

#include "absl/flags/declare.h"

ABSL_DECLARE_FLAG(bool, resume);

#endif  // PONDER_CLI_RESUME_FLAG_H_
