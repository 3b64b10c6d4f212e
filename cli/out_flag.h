// --out, the output folder shared by the commands that write one: the run
// directory of `ponder run` and `ponder learner`, the sweep directory of
// `ponder sweep`. Defined once here because a flag name can only be defined
// once per binary.
#ifndef PONDER_CLI_OUT_FLAG_H_
#define PONDER_CLI_OUT_FLAG_H_

#include <string>

#include "absl/flags/declare.h"

ABSL_DECLARE_FLAG(std::string, out);

#endif  // PONDER_CLI_OUT_FLAG_H_
