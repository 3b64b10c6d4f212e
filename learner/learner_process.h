// The learner process: owns the replay buffer and the network, trains, ships
// weights to actors and keeps the run's global time budget.
//
//   LearnerOptions options;  // learner/learner_parts.h
//   options.bind = "tcp://127.0.0.1:5555";
//   options.out_dir = "runs/cartpole-8";
//   absl::Status status = RunLearner(config, options, [] { return false; });
//
// It sets up what a LearnerSession works with (learner/learner_session.h:
// the training schedule, the bound socket, the run directory with its
// config.json and endpoint file) and runs the session to the end of the
// budget, or until `interrupted()` turns true. The conversation with the
// actors is described in proto/ponder.proto, the files in
// docs/run_directory.md.
#ifndef PONDER_LEARNER_LEARNER_PROCESS_H_
#define PONDER_LEARNER_LEARNER_PROCESS_H_

#include <string>

#include "absl/functional/function_ref.h"
#include "absl/status/status.h"
#include "settings/experiment_config.h"
#include "learner/learner_parts.h"

namespace ponder {

absl::Status RunLearner(const ExperimentConfig& config,
                        const LearnerOptions& options,
                        absl::FunctionRef<bool()> interrupted);

}  // namespace ponder

#endif  // PONDER_LEARNER_LEARNER_PROCESS_H_
