#include "learner/training_schedule.h"

#include <utility>

#include "common/seed_mix.h"
#include "common/status_macros.h"
#include "learner/training_pass.h"
#include "transport/convert.h"

namespace ponder {

void LossMeans::Add(double l, double v, double p, int64_t n) {
  loss += l * n;
  value_loss += v * n;
  policy_loss += p * n;
  updates += n;
}

absl::StatusOr<std::unique_ptr<TrainingSchedule>> TrainingSchedule::Create(
    const ExperimentConfig& config, const NetworkOptions& network,
    int episode_steps) {
  PONDER_ASSIGN_OR_RETURN(
      PolicyValueNetwork initial,
      PolicyValueNetwork::Create(network,
                                 MixSeed(config.seed, kLearnerNetworkStream)));
  std::unique_ptr<TrainingSchedule> training(
      new TrainingSchedule(config, std::move(initial), episode_steps));
  TrainerOptions options;
  options.learning_rate = static_cast<float>(config.learning_rate);
  options.adam_epsilon = static_cast<float>(config.adam_epsilon);
  options.max_global_norm = static_cast<float>(config.max_global_norm);
  PONDER_RETURN_IF_ERROR(options.Validate());
  training->trainer_ =
      std::make_unique<Trainer>(options, training->network_.get());
  return training;
}

TrainingSchedule::TrainingSchedule(const ExperimentConfig& config,
                                   PolicyValueNetwork network,
                                   int episode_steps)
    : config_(config),
      schedule_(config.ResolvedSchedule()),
      updates_per_sample_(config.ResolvedUpdatesPerSample(episode_steps)),
      network_(std::make_unique<PolicyValueNetwork>(std::move(network))),
      buffer_(static_cast<size_t>(config.replay_capacity)),
      replay_composition_(config.replay_capacity),
      rng_(MixSeed(config.seed, kLearnerReplayStream)),
      minibatch_(config.batch_size) {}

int64_t TrainingSchedule::AddEpisode(const proto::SampleBatch& batch,
                                     uint64_t current_weights_version) {
  last_episode_.clear();
  if (!sync() && batch.weights_version() + config_.max_weights_lag <
                     current_weights_version) {
    return batch.samples_size();
  }
  for (const proto::Sample& sample : batch.samples()) {
    last_episode_.push_back(FromProto(sample));
    buffer_.Add(last_episode_.back());
  }
  replay_composition_.Add(static_cast<int64_t>(last_episode_.size()),
                          batch.result().terminated());
  samples_accepted_ += static_cast<int64_t>(last_episode_.size());
  return 0;
}

absl::Status TrainingSchedule::TrainOnEpisode() {
  TrainingPassOptions pass;
  pass.batch_size = config_.batch_size;
  PONDER_ASSIGN_OR_RETURN(TrainingPassReport report,
                          RunEpisodeTrainingPass(pass, buffer_, last_episode_,
                                                 trainer_.get(), &rng_));
  counts_.updates += report.updates;
  counts_.update_samples += report.samples;
  counts_.training_calls += report.calls;
  skipped_updates_ += report.skipped;
  losses_since_publish_.Add(report.mean_loss, report.mean_value_loss,
                            report.mean_policy_loss,
                            report.updates - report.skipped);
  return absl::OkStatus();
}

bool TrainingSchedule::AsyncWorkDue() const {
  return !sync() && buffer_.size() >= static_cast<size_t>(config_.batch_size) &&
         static_cast<double>(counts_.updates) <
             updates_per_sample_ * static_cast<double>(samples_accepted_);
}

absl::Status TrainingSchedule::Step(bool first_of_call) {
  std::uniform_int_distribution<size_t> pick(0, buffer_.size() - 1);
  for (const Sample*& sample : minibatch_) sample = &buffer_.at(pick(rng_));
  PONDER_ASSIGN_OR_RETURN(TrainStepReport report, trainer_->Step(minibatch_));
  counts_.updates += 1;
  counts_.update_samples += config_.batch_size;
  counts_.training_calls += first_of_call ? 1 : 0;
  if (report.skipped) {
    ++skipped_updates_;
  } else {
    losses_since_publish_.Add(report.loss, report.value_loss,
                              report.policy_loss, 1);
  }
  return absl::OkStatus();
}

bool TrainingSchedule::PublishDue() const {
  return counts_.updates - updates_at_publish_ >= config_.publish_every;
}

LossMeans TrainingSchedule::TakeLossesSincePublish() {
  updates_at_publish_ = counts_.updates;
  return std::exchange(losses_since_publish_, LossMeans());
}

}  // namespace ponder
