// `ponder actor`: one actor process (see actor/actor_process.h). Connects to
// the learner at --connect, retrying for --connect_timeout, and plays until
// the learner stops it, the budget ends or SIGTERM/SIGINT arrives. A learner
// with CURVE keys needs --curve_key and --learner_key (cli/key_flags.h).
#include <cstdio>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/time/time.h"
#include "actor/actor_process.h"
#include "cli/connect_flag.h"
#include "cli/experiment_flags.h"
#include "cli/key_flags.h"
#include "cli/subcommand.h"
#include "common/interrupt.h"

ABSL_FLAG(std::string, actor_name, "",
          "A name for logs (default: hostname-pid); the learner assigns the "
          "index that names the actor in the run's files.");
ABSL_FLAG(absl::Duration, connect_timeout, absl::Seconds(120),
          "How long to keep trying to reach the learner.");
ABSL_FLAG(absl::Duration, learner_timeout, absl::Seconds(300),
          "How long a connected learner may stay silent before the actor "
          "gives up (a dropped connection is noticed within seconds).");

namespace ponder::cli {
namespace {

int RunActorMain(const std::vector<char*>& args) {
  if (!args.empty()) {
    std::fprintf(stderr, "ponder actor: unexpected argument '%s'\n", args[0]);
    return 2;
  }
  absl::StatusOr<ExperimentConfig> config = ExperimentConfigFromFlags();
  absl::StatusOr<std::string> endpoint = ConnectEndpointFromFlag();
  absl::Status valid = config.ok() ? endpoint.status() : config.status();
  ActorOptions options;
  options.name = absl::GetFlag(FLAGS_actor_name);
  options.connect_timeout_s =
      absl::ToDoubleSeconds(absl::GetFlag(FLAGS_connect_timeout));
  options.learner_timeout_s =
      absl::ToDoubleSeconds(absl::GetFlag(FLAGS_learner_timeout));
  if (valid.ok() &&
      (options.connect_timeout_s <= 0 || options.learner_timeout_s <= 0)) {
    valid = absl::InvalidArgumentError(
        "--connect_timeout and --learner_timeout must be positive durations");
  }
  if (valid.ok()) {
    absl::StatusOr<SocketSecurity> security = PeerSecurityFromFlags();
    valid = security.status();
    if (valid.ok()) options.security = *std::move(security);
  }
  if (!valid.ok()) {
    std::fprintf(stderr, "ponder actor: %s\n",
                 std::string(valid.message()).c_str());
    return 2;
  }
  options.connect = *endpoint;
  InstallInterruptHandler();
  absl::Status status =
      RunActor(*config, options, [] { return InterruptRequested(); });
  if (!status.ok()) {
    std::fprintf(stderr, "ponder actor: %s%s\n",
                 std::string(status.message()).c_str(),
                 absl::IsDeadlineExceeded(status)
                     ? UnansweredHint(options.security).c_str()
                     : "");
    return 1;
  }
  return 0;
}

}  // namespace

extern const Subcommand kActorCommand;
const Subcommand kActorCommand = {
    "actor",
    "an actor process: connect to the learner at --connect and play",
    ExperimentFlagNames({"connect", "actor_name", "connect_timeout",
                         "learner_timeout", "curve_key", "learner_key"}),
    &RunActorMain,
};

}  // namespace ponder::cli
