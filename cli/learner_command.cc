// `ponder learner`: the learner process of one run (see
// learner/learner_process.h). Binds --bind, waits for --actors actors and
// writes the run directory --out. SIGTERM/SIGINT end the run cleanly. An
// address other hosts reach needs CURVE keys (cli/key_flags.h) or
// --insecure.
#include <cstdio>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "cli/experiment_flags.h"
#include "cli/key_flags.h"
#include "cli/out_flag.h"
#include "cli/resume_flag.h"
#include "cli/subcommand.h"
#include "cli/watch_flags.h"
#include "common/exit_reason.h"
#include "common/interrupt.h"
#include "learner/learner_process.h"
#include "transport/socket.h"

ABSL_FLAG(std::string, bind, "tcp://127.0.0.1:5555",
          "The one endpoint the learner binds; actors and probes connect to "
          "it. A port of * lets the system pick one; the endpoint bound is "
          "written to --out's endpoint file. An address other hosts reach "
          "(tcp://*:5555, 0.0.0.0, a host's address) needs --curve_key and "
          "--authorized_keys (see `ponder keygen`), or --insecure.");

namespace ponder::cli {
namespace {

int RunLearnerMain(const std::vector<char*>& args) {
  if (!args.empty()) {
    std::fprintf(stderr, "ponder learner: unexpected argument '%s'\n", args[0]);
    return 2;
  }
  absl::StatusOr<ExperimentConfig> config = ExperimentConfigFromFlags();
  absl::Status valid = config.status();
  LearnerOptions options;
  options.bind = absl::GetFlag(FLAGS_bind);
  options.out_dir = absl::GetFlag(FLAGS_out);
  options.resume = absl::GetFlag(FLAGS_resume);
  options.metrics_bind = absl::GetFlag(FLAGS_metrics_bind);
  if (valid.ok() && options.out_dir.empty()) {
    valid = absl::InvalidArgumentError(
        "--out must name the run directory, e.g. --out=runs/test");
  }
  if (valid.ok()) valid = CheckEndpointPort("--bind", options.bind);
  if (valid.ok() && !options.metrics_bind.empty()) {
    valid = ParseHttpBind(options.metrics_bind, "--metrics_bind").status();
  }
  if (valid.ok()) {
    absl::StatusOr<SocketSecurity> security =
        LearnerSecurityFromFlags(options.bind);
    valid = security.status();
    if (valid.ok()) options.security = *std::move(security);
  }
  if (!valid.ok()) {
    std::fprintf(stderr, "ponder learner: %s\n",
                 std::string(valid.message()).c_str());
    return 2;
  }
  InstallInterruptHandler();
  absl::Status status =
      RunLearner(*config, options, [] { return InterruptRequested(); });
  if (!status.ok()) {
    std::fprintf(stderr, "ponder learner: %s\n",
                 std::string(status.message()).c_str());
    // To `ponder run` even when the log cannot take it (a full disk).
    ReportExitReason(status.message());
    // A run that cannot start where asked is a usage error, like a bad flag.
    return absl::IsAlreadyExists(status) || absl::IsFailedPrecondition(status)
               ? 2
               : 1;
  }
  return 0;
}

}  // namespace

extern const Subcommand kLearnerCommand;
const Subcommand kLearnerCommand = {
    "learner",
    "the learner process: bind --bind, train, write the run directory --out",
    ExperimentFlagNames({"bind", "out", "resume", "curve_key",
                         "authorized_keys", "insecure", "metrics_bind"}),
    &RunLearnerMain,
};

}  // namespace ponder::cli
