#include "learner/training_schedule.h"

#include <sstream>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/seed_mix.h"
#include "common/status_macros.h"
#include "learner/training_pass.h"
#include "learner/training_state_file.h"
#include "net/checkpoint.h"
#include "proto/checkpoint.pb.h"
#include "transport/convert.h"

namespace ponder {
namespace {

absl::Status CheckSetting(const std::string& path, const char* name,
                          int64_t saved, int64_t configured) {
  if (saved == configured) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrCat("training state ", path, " was saved with ", name, " ",
                   saved, ", this run has ", configured));
}

struct Replay {
  ReplayBuffer buffer;
  ReplayComposition composition;
};

// The saved replay buffer and its composition, which must agree.
absl::StatusOr<Replay> RestoreReplay(const proto::TrainingState& state,
                                     int capacity, int observation_size,
                                     int num_actions,
                                     const std::string& where) {
  PONDER_ASSIGN_OR_RETURN(
      std::vector<Sample> samples,
      SamplesFromBlock(state.replay(), observation_size, num_actions,
                       absl::StrCat(where, "'s replay buffer")));
  if (samples.size() > static_cast<size_t>(capacity)) {
    return absl::DataLossError(
        absl::StrCat(where, " holds ", samples.size(),
                     " replay samples, more than its replay_capacity"));
  }
  Replay replay{ReplayBuffer(static_cast<size_t>(capacity)),
                ReplayComposition(capacity)};
  for (Sample& sample : samples) replay.buffer.Add(std::move(sample));
  int64_t composed = 0;
  for (const proto::ReplayEpisode& episode : state.replay_episodes()) {
    if (episode.samples() <= 0) {
      return absl::DataLossError(absl::StrCat(
          where, " has a replay episode of ", episode.samples(), " samples"));
    }
    composed += episode.samples();
    replay.composition.Add(episode.samples(), episode.terminated());
  }
  if (composed != static_cast<int64_t>(replay.buffer.size())) {
    return absl::DataLossError(absl::StrCat(
        where, "'s replay composition counts ", composed,
        " samples, its replay buffer holds ", replay.buffer.size()));
  }
  return replay;
}

}  // namespace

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
  PONDER_ASSIGN_OR_RETURN(UpdateReport report, trainer_->Update(minibatch_));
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

absl::Status TrainingSchedule::SaveState(const std::string& path) const {
  proto::TrainingState state;
  state.set_schedule(ToProto(schedule_));
  state.set_replay_capacity(config_.replay_capacity);
  state.set_batch_size(config_.batch_size);
  PONDER_ASSIGN_OR_RETURN(*state.mutable_network_checkpoint(),
                          EncodeCheckpoint(trainer_->ToCheckpoint()));
  // Oldest first: where the ring starts in memory is not observable.
  for (size_t i = 0; i < buffer_.size(); ++i) {
    AppendSample(buffer_.at(i), state.mutable_replay());
  }
  for (const auto& [samples, terminated] : replay_composition_.episodes()) {
    proto::ReplayEpisode* episode = state.add_replay_episodes();
    episode->set_samples(samples);
    episode->set_terminated(terminated);
  }
  std::ostringstream rng;
  rng << rng_;
  state.set_replay_rng(rng.str());
  ToProto(counts_, state.mutable_counts());
  state.set_samples_accepted(samples_accepted_);
  state.set_updates_at_publish(updates_at_publish_);
  proto::LossSums* losses = state.mutable_losses_since_publish();
  losses->set_updates(losses_since_publish_.updates);
  losses->set_loss(losses_since_publish_.loss);
  losses->set_value_loss(losses_since_publish_.value_loss);
  losses->set_policy_loss(losses_since_publish_.policy_loss);
  for (const Sample& sample : last_episode_) {
    AppendSample(sample, state.mutable_last_episode());
  }
  return WriteTrainingState(path, state);
}

absl::Status TrainingSchedule::LoadState(const std::string& path) {
  PONDER_ASSIGN_OR_RETURN(proto::TrainingState state, ReadTrainingState(path));
  if (state.schedule() != ToProto(schedule_)) {
    return absl::InvalidArgumentError(
        absl::StrCat("training state ", path, " was saved with schedule ",
                     proto::Schedule_Name(state.schedule()), ", this run has ",
                     proto::Schedule_Name(ToProto(schedule_))));
  }
  PONDER_RETURN_IF_ERROR(CheckSetting(path, "replay_capacity",
                                      state.replay_capacity(),
                                      config_.replay_capacity));
  PONDER_RETURN_IF_ERROR(
      CheckSetting(path, "batch_size", state.batch_size(), config_.batch_size));
  const std::string where = absl::StrCat("training state ", path);
  PONDER_ASSIGN_OR_RETURN(Checkpoint checkpoint,
                          DecodeCheckpoint(state.network_checkpoint(), where));
  if (!(checkpoint.shape == network_->options())) {
    return absl::InvalidArgumentError(
        absl::StrCat(where, " was saved for a network of shape ",
                     checkpoint.shape.ShapeString(), ", this run's is ",
                     network_->options().ShapeString()));
  }

  // Everything is rebuilt aside and swapped in only once all of it checked.
  const int observation_size = static_cast<int>(network_->observation_size());
  const int num_actions = static_cast<int>(network_->num_actions());
  PONDER_ASSIGN_OR_RETURN(Replay replay,
                          RestoreReplay(state, config_.replay_capacity,
                                        observation_size, num_actions, where));
  std::mt19937_64 rng;
  std::istringstream rng_text(state.replay_rng());
  rng_text >> rng;
  if (rng_text.fail()) {
    return absl::DataLossError(
        absl::StrCat(where, " has an unreadable replay RNG state"));
  }
  PONDER_ASSIGN_OR_RETURN(
      std::vector<Sample> last_episode,
      SamplesFromBlock(state.last_episode(), observation_size, num_actions,
                       absl::StrCat(where, "'s last episode")));
  const proto::LossSums& losses = state.losses_since_publish();
  if (state.samples_accepted() < 0 || state.updates_at_publish() < 0 ||
      losses.updates() < 0) {
    return absl::DataLossError(
        absl::StrCat(where, " has a negative sample or update count"));
  }
  PONDER_RETURN_IF_ERROR(trainer_->RestoreCheckpoint(checkpoint, where));

  buffer_ = std::move(replay.buffer);
  replay_composition_ = std::move(replay.composition);
  rng_ = rng;
  counts_ = FromProto(state.counts());
  samples_accepted_ = state.samples_accepted();
  updates_at_publish_ = state.updates_at_publish();
  losses_since_publish_ = {losses.updates(), losses.loss(), losses.value_loss(),
                           losses.policy_loss()};
  last_episode_ = std::move(last_episode);
  return absl::OkStatus();
}

}  // namespace ponder
