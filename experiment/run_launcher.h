// Starts one run as a learner and N actors on loopback, shows its
// progress and waits for it: the engine behind `ponder run`.
//
//   RunLaunchOptions options;
//   options.out_dir = "runs/cartpole-8";
//   options.config = config;  // validated, e.g. config.actors = 2
//   PONDER_ASSIGN_OR_RETURN(RunOutcome outcome, LaunchRun(options));
//
// The caller validates the configuration first and makes sure out_dir does
// not hold a run; LaunchRun creates out_dir and out_dir/logs, starts `BINARY
// learner --bind=tcp://127.0.0.1:* --out=DIR ARGS` with ARGS =
// ToFlagArgs(config) (settings/experiment_settings.h), waits for the learner to
// write the endpoint it was given to DIR/endpoint (docs/run_directory.md),
// then starts config.actors x `BINARY actor --connect=ENDPOINT
// --actor_name=actor-i ARGS`, each logging to out_dir/logs/<name>.log. The
// system picks the port as the learner binds it, so runs started together
// never race for one.
//
// If the learner exits or publishes no endpoint within endpoint_timeout_s,
// or fails later, the actors are stopped and the error names it and quotes
// the tail of its log. An actor that fails never stops the run: the display
// says which one and quotes its log, and it is started again, with the same
// name and arguments (the learner gives it the slot it left), up to
// restart_actors times per slot. Only when every actor has failed with no
// restart left is the learner stopped (SIGTERM, so it writes what it
// recorded) and an error returned. On SIGINT/SIGTERM (see interrupt.h) the
// learner gets SIGTERM and writes its report, then the actors are stopped.
//
// With `resume`, out_dir holds a run that stopped unfinished: the learner
// gets --resume and continues it from its last checkpoint (the caller checks
// that the run is neither finished nor live, and passes the configuration
// it ran with, rundir/run_reader.h), and every log is appended to.
#ifndef PONDER_EXPERIMENT_RUN_LAUNCHER_H_
#define PONDER_EXPERIMENT_RUN_LAUNCHER_H_

#include <cstdio>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "settings/experiment_config.h"

namespace ponder {

struct RunLaunchOptions {
  std::string binary = "/proc/self/exe";  // the `ponder` executable
  std::string out_dir;                    // required
  // The experiment, given to the learner and every actor as flags.
  ExperimentConfig config;
  // Where progress goes; nullptr shows none.
  FILE* display = stdout;
  // Rewrite one line in place (a terminal) rather than print plain lines.
  bool rewrite_line = false;
  double plain_line_every_s = 5.0;  // between plain progress lines
  double poll_every_s = 0.2;        // how often children and progress are read
  // How long the learner may take to bind and publish its endpoint.
  double endpoint_timeout_s = 60.0;
  // After the learner ends, how long actors get to notice and exit.
  double actor_exit_grace_s = 5.0;
  // How long the learner gets after SIGTERM to write its report.
  double learner_report_grace_s = 10.0;
  // How often each actor slot may get a new actor after one failed (>= 0).
  int restart_actors = 0;
  // Continue the run in out_dir rather than start one.
  bool resume = false;
  // More flags for the learner and for every actor: their CURVE keys
  // (`ponder run` makes them for each run, cli/run_keys.h).
  std::vector<std::string> learner_flags;
  std::vector<std::string> actor_flags;
};

struct RunOutcome {
  bool interrupted = false;  // stopped by SIGINT/SIGTERM
};

absl::StatusOr<RunOutcome> LaunchRun(const RunLaunchOptions& options);

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_RUN_LAUNCHER_H_
