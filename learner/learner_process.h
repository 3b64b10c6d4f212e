// The learner process: owns the replay buffer and the network, trains, ships
// weights to actors and keeps the run's global time budget.
//
//   LearnerOptions options;
//   options.bind = "tcp://*:5555";
//   options.out_dir = "runs/cartpole-8";
//   absl::Status status = RunLearner(config, options, [] { return false; });
//
// It binds one ROUTER endpoint, welcomes actors whose settings agree (and
// refuses the others, naming the first differing setting), hands each the
// current weights at once, and starts the budget when config.actors actors
// hold them. Schedules: sync runs the original per-episode training pass on
// every finished episode and publishes the result; async trains continuously
// at updates_per_sample and publishes every publish_every updates, dropping
// samples more than max_weights_lag versions old. At the deadline, or when
// `interrupted()` turns true, it tells actors to stop, waits briefly for
// their final ledgers and writes the report files and the checkpoint (see
// docs/run_directory.md). Bad messages are logged, counted and dropped.
#ifndef PONDER_LEARNER_LEARNER_PROCESS_H_
#define PONDER_LEARNER_LEARNER_PROCESS_H_

#include <string>

#include "absl/functional/function_ref.h"
#include "absl/status/status.h"
#include "common/experiment_config.h"

namespace ponder {

struct LearnerOptions {
  std::string bind;     // required, e.g. "tcp://*:5555"
  std::string out_dir;  // required: the run directory
  double progress_every_s = 0.5;
  // After Stop, how long actors get to send their final ledgers.
  double stop_grace_s = 3.0;
  // Largest number of async updates between two looks at the inbox.
  int updates_per_poll = 8;
};

absl::Status RunLearner(const ExperimentConfig& config,
                        const LearnerOptions& options,
                        absl::FunctionRef<bool()> interrupted);

}  // namespace ponder

#endif  // PONDER_LEARNER_LEARNER_PROCESS_H_
