#include "cli/resume_flag.h"

#include "absl/flags/flag.h"

ABSL_FLAG(bool, resume, false,
          "Continue the unfinished run in --out from its config.json and last "
          "checkpoint rather than start one (learner, run). `ponder run "
          "--resume` refuses a finished or still running run, and experiment "
          "flags that disagree with the run's configuration.");
