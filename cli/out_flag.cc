#include "cli/out_flag.h"

#include "absl/flags/flag.h"

ABSL_FLAG(std::string, out, "",
          "Output folder: the run directory (run, learner), the sweep "
          "directory (sweep), the combined tables (compare), or where eval.csv "
          "goes (eval; default: the run directory). `ponder run` and `ponder "
          "sweep` refuse a folder that "
          "exists and holds something else.");
