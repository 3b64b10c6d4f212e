// The learner session's training and publishing: when the TrainingSchedule
// trains (on each finished episode, or between looks at the inbox), what its
// work costs a modeled budget, and how each new weights version reaches the
// actors and learner.csv.
//
//   LearnerTraining training(config, options, parts, state, ...);
//   PONDER_RETURN_IF_ERROR(training.TrainOnEpisode());  // sync
//   PONDER_RETURN_IF_ERROR(training.TrainAsync());      // async, each turn
//
// An actor is sent the newest weights only once it acknowledged the
// previous ones (learner/actor_roster.h), so publishing never floods one.
#ifndef PONDER_LEARNER_LEARNER_TRAINING_H_
#define PONDER_LEARNER_LEARNER_TRAINING_H_

#include <cstdint>
#include <string>

#include "absl/status/status.h"
#include "settings/experiment_config.h"
#include "budget/budget_meter.h"
#include "budget/time_ledger.h"
#include "learner/actor_outbox.h"
#include "learner/actor_roster.h"
#include "learner/learner_parts.h"
#include "learner/run_statistics.h"
#include "proto/ponder.pb.h"

namespace ponder {

class LearnerTraining {
 public:
  // All must outlive it; `state` is the run's, as it changes. `stats` is
  // read for learner.csv's sample counts.
  LearnerTraining(const ExperimentConfig& config, const LearnerOptions& options,
                  const LearnerParts& parts, const proto::RunState& state,
                  TimeLedger* ledger, BudgetMeter* budget, ActorRoster* roster,
                  const RunStatistics& stats, ActorOutbox* outbox);

  // A resumed run goes on from its weights version, whose parameters
  // parts.training already holds.
  void Restore(uint64_t weights_version);

  // Sync: the training pass on the episode added last, then a publication.
  absl::Status TrainOnEpisode();
  // Async: up to options.updates_per_poll updates while the run is running,
  // publishing whenever due.
  absl::Status TrainAsync();
  // A modeled budget charges the learner's own operations so far.
  void ChargeTraining();

  // `actor` acknowledged weights `version`: it may get the newest now.
  absl::Status OnWeightsAck(const std::string& peer, ActorEntry* actor,
                            uint64_t version);
  // The newest weights, unless `actor` has some in flight or holds them.
  absl::Status SendWeights(const std::string& peer, ActorEntry* actor);

  uint64_t weights_version() const { return weights_version_; }

 private:
  // A new weights version: to every actor that may have it, and a row of
  // learner.csv.
  absl::Status Publish();
  bool running() const { return state_ == proto::RUN_STATE_RUNNING; }

  const ExperimentConfig& config_;
  const LearnerOptions& options_;
  const LearnerParts& parts_;
  const proto::RunState& state_;
  TimeLedger* ledger_;
  BudgetMeter* budget_;
  ActorRoster* roster_;
  const RunStatistics& stats_;
  ActorOutbox* outbox_;
  uint64_t weights_version_ = 0;
  proto::Envelope weights_message_;  // the newest weights, encoded once
};

}  // namespace ponder

#endif  // PONDER_LEARNER_LEARNER_TRAINING_H_
