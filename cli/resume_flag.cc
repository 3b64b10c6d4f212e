#include "cli/resume_flag.h"

#include "absl/flags/flag.h"

ABSL_FLAG(bool, resume, false,
          "Continue the unfinished run in --out from its last resume point "
          "(written at every checkpoint and when a learner is stopped) rather "
          "than start one. `ponder learner --resume` starts the run if --out "
          "holds none yet, so a restarted Kubernetes Job resumes; without "
          "--resume it refuses a directory holding a run. `ponder run "
          "--resume` refuses a finished or still running run, and experiment "
          "flags that disagree with the run's configuration.");
