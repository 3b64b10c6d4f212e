// The learner's training: the replay buffer, the network and its trainer,
// run on one of two schedules.
//
//   PONDER_ASSIGN_OR_RETURN(auto training,
//                           TrainingSchedule::Create(config, shape.network,
//                                                    episode_steps));
//   training->AddEpisode(batch, weights_version);
//   if (training->sync()) PONDER_RETURN_IF_ERROR(training->TrainOnEpisode());
//   while (training->AsyncWorkDue()) PONDER_RETURN_IF_ERROR(training->Step());
//
// Sync (the paper's) runs the original per-episode training pass on every
// finished episode; async trains continuously at updates_per_sample updates
// per accepted sample, dropping episodes planned with weights more than
// max_weights_lag versions old. Either way the caller publishes: every
// episode (sync) or every publish_every updates (PublishDue()).
#ifndef PONDER_LEARNER_TRAINING_SCHEDULE_H_
#define PONDER_LEARNER_TRAINING_SCHEDULE_H_

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "budget/operation_counts.h"
#include "settings/experiment_config.h"
#include "common/sample.h"
#include "learner/replay_buffer.h"
#include "learner/replay_composition.h"
#include "net/network.h"
#include "net/trainer.h"
#include "proto/ponder.pb.h"
#include "settings/experiment_config.h"

namespace ponder {

// Means of the trainer's losses over some updates.
struct LossMeans {
  int64_t updates = 0;
  double loss = 0.0, value_loss = 0.0, policy_loss = 0.0;
  void Add(double l, double v, double p, int64_t n);
  double Mean(double sum) const { return updates > 0 ? sum / updates : 0.0; }
};

class TrainingSchedule {
 public:
  // The network is initialised from `config.seed`'s network stream and the
  // shuffles draw from its replay stream (common/seed_mix.h).
  static absl::StatusOr<std::unique_ptr<TrainingSchedule>> Create(
      const ExperimentConfig& config, const NetworkOptions& network,
      int episode_steps);

  bool sync() const { return schedule_ == Schedule::kSync; }
  Schedule schedule() const { return schedule_; }
  double updates_per_sample() const { return updates_per_sample_; }

  // Buffers a batch's samples unless too stale for async training (then
  // none is kept); returns how many were dropped.
  int64_t AddEpisode(const proto::SampleBatch& batch,
                     uint64_t current_weights_version);
  // Sync: the original's training pass over the buffer and the episode
  // added last.
  absl::Status TrainOnEpisode();
  // Async: whether an update is owed, and one update.
  bool AsyncWorkDue() const;
  absl::Status Step(bool first_of_call);
  // Async: whether publish_every updates passed since the last publication.
  bool PublishDue() const;
  // The loss means since the last call; marks a publication.
  LossMeans TakeLossesSincePublish();

  const Parameters& parameters() const { return network_->parameters(); }
  const ReplayBuffer& buffer() const { return buffer_; }
  double replay_terminated_share() const {
    return replay_composition_.TerminatedShare();
  }
  // Updates run, and of those the ones the trainer skipped because their
  // loss or gradient was not finite (parameters and Adam state untouched).
  int64_t updates() const { return counts_.updates; }
  int64_t skipped_updates() const { return skipped_updates_; }
  int64_t samples_accepted() const { return samples_accepted_; }
  // The learner's own operations, for the modeled clock.
  const OperationCounts& counts() const { return counts_; }
  absl::Status SaveCheckpoint(const std::string& path) const {
    return trainer_->SaveCheckpoint(path);
  }

  // Everything the schedule needs to go on as if it had never stopped
  // (proto/checkpoint.proto TrainingState: parameters and Adam state, the
  // replay buffer and its composition, the shuffle RNG, the counts, the
  // losses since the last publication and the episode added last), written
  // atomically to one file. Call it between the calls above.
  absl::Status SaveState(const std::string& path) const;
  // Replaces this schedule's state with the one SaveState wrote; the same
  // calls then give the same parameters, losses and counts, bit for bit.
  // Errors, with nothing changed: NotFound; DataLoss for a file that is
  // torn, corrupt, of another format version or inconsistent;
  // InvalidArgument naming the setting for a state saved with another
  // schedule, replay_capacity, batch_size or network shape.
  absl::Status LoadState(const std::string& path);

 private:
  TrainingSchedule(const ExperimentConfig& config, PolicyValueNetwork network,
                   int episode_steps);

  const ExperimentConfig& config_;
  Schedule schedule_;
  double updates_per_sample_;
  std::unique_ptr<PolicyValueNetwork> network_;
  std::unique_ptr<Trainer> trainer_;
  ReplayBuffer buffer_;
  ReplayComposition replay_composition_;
  std::mt19937_64 rng_;
  std::vector<Sample> last_episode_;
  std::vector<const Sample*> minibatch_;
  OperationCounts counts_;
  int64_t samples_accepted_ = 0;
  int64_t skipped_updates_ = 0;
  int64_t updates_at_publish_ = 0;
  LossMeans losses_since_publish_;
};

}  // namespace ponder

#endif  // PONDER_LEARNER_TRAINING_SCHEDULE_H_
