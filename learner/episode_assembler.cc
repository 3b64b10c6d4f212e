#include "learner/episode_assembler.h"

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "transport/validation.h"

namespace ponder {

EpisodeAssembler::EpisodeAssembler(const WireShape& shape) : shape_(shape) {}

absl::Status EpisodeAssembler::Append(const proto::SampleBatch& batch,
                                      proto::SampleBatch* episode) const {
  const std::string where = absl::StrCat("sample_batch: part ", batch.part(),
                                         " of episode ", batch.episode());
  if (batch.part() != episode->part() + 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        where, " out of order: part ", episode->part() + 1, " was next"));
  }
  if (batch.episode() != episode->episode() ||
      batch.weights_version() != episode->weights_version()) {
    return absl::InvalidArgumentError(absl::StrCat(
        where, " (weights ", batch.weights_version(),
        ") does not belong to the pending episode ", episode->episode(),
        " (weights ", episode->weights_version(), ")"));
  }
  if (episode->samples_size() + batch.samples_size() >
      shape_.max_episode_steps) {
    return absl::InvalidArgumentError(absl::StrCat(
        where, " brings the episode to ",
        episode->samples_size() + batch.samples_size(),
        " samples, more than the time limit ", shape_.max_episode_steps));
  }
  for (const proto::Sample& sample : batch.samples()) {
    *episode->add_samples() = sample;
  }
  episode->set_sequence(batch.sequence());
  episode->set_part(batch.part());
  episode->set_last_part(batch.last_part());
  *episode->mutable_counts() = batch.counts();
  if (batch.last_part()) {
    *episode->mutable_result() = batch.result();
    *episode->mutable_resume_point() = batch.resume_point();
  }
  return absl::OkStatus();
}

absl::StatusOr<const proto::SampleBatch*> EpisodeAssembler::Add(
    int actor, const proto::SampleBatch& batch) {
  auto pending = pending_.find(actor);
  const bool outstanding =
      pending != pending_.end() && !pending->second.last_part();
  if (batch.part() == 0) {
    if (outstanding) {
      const int64_t dropped = pending->second.episode();
      pending_.erase(pending);
      return absl::InvalidArgumentError(absl::StrCat(
          "sample_batch: episode ", batch.episode(),
          " begins before the parts of episode ", dropped, " are complete"));
    }
    if (batch.last_part()) {
      if (pending != pending_.end()) pending_.erase(pending);
      return &batch;
    }
    pending_[actor] = batch;
    return nullptr;
  }
  if (!outstanding) {
    return absl::InvalidArgumentError(
        absl::StrCat("sample_batch: part ", batch.part(), " of episode ",
                     batch.episode(), " without its earlier parts"));
  }
  proto::SampleBatch& episode = pending->second;
  absl::Status status = Append(batch, &episode);
  if (status.ok() && episode.last_part()) {
    status = ValidateEpisode(episode, shape_);
  }
  if (!status.ok()) {
    pending_.erase(pending);
    return status;
  }
  return episode.last_part() ? &episode : nullptr;
}

int EpisodeAssembler::pending_samples() const {
  int samples = 0;
  for (const auto& [actor, episode] : pending_) {
    if (!episode.last_part()) samples += episode.samples_size();
  }
  return samples;
}

}  // namespace ponder
