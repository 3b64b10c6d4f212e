#include "cli/out_flag.h"

#include "absl/flags/flag.h"

ABSL_FLAG(std::string, out, "",
          "Output folder: the run directory (run, learner) or the sweep "
          "directory (sweep). `ponder run` and `ponder sweep` refuse a folder "
          "that exists and holds something else.");
