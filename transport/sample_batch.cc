#include "transport/sample_batch.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "transport/convert.h"

namespace ponder {

SampleBatchBuilder::SampleBatchBuilder(const SampleBatchHeader& header)
    : batch_(envelope_.mutable_sample_batch()) {
  envelope_.set_protocol_version(proto::PROTOCOL_VERSION_CURRENT);
  batch_->set_sequence(header.sequence);
  batch_->set_episode(header.episode);
  batch_->set_actor_index(header.actor_index);
  batch_->set_weights_version(header.weights_version);
}

void SampleBatchBuilder::AddSample(const Sample& sample, int traces) {
  proto::Sample* out = batch_->add_samples();
  out->mutable_observation()->Add(sample.observation.begin(),
                                  sample.observation.end());
  out->mutable_policy()->Add(sample.policy.begin(), sample.policy.end());
  out->set_value(sample.value);
  out->set_traces(traces);
  // Left absent at the default, so a run that never weights sends what it
  // sent before the fields existed.
  if (sample.policy_weight != 1.0f)
    out->set_policy_weight(sample.policy_weight);
  if (sample.value_weight != 1.0f) out->set_value_weight(sample.value_weight);
  traces_ += traces;
}

std::vector<proto::Envelope> SampleBatchBuilder::FinishInParts(
    const OperationCounts& counts, int max_samples_per_part) {
  const int length = batch_->samples_size();
  batch_->mutable_result()->set_length(length);
  batch_->mutable_result()->set_traces_per_step(
      length > 0 ? static_cast<double>(traces_) / length : 0.0);
  ToProto(counts, batch_->mutable_counts());
  const int size = std::max(1, max_samples_per_part);
  const int parts = length == 0 ? 1 : 1 + (length - 1) / size;
  std::vector<proto::Envelope> envelopes(parts);
  if (parts == 1) {
    batch_->set_last_part(true);
    envelopes[0] = std::move(envelope_);
    return envelopes;
  }
  for (int part = 0; part < parts; ++part) {
    proto::Envelope& envelope = envelopes[part];
    envelope.set_protocol_version(envelope_.protocol_version());
    proto::SampleBatch* out = envelope.mutable_sample_batch();
    out->set_sequence(batch_->sequence() + part);
    out->set_episode(batch_->episode());
    out->set_actor_index(batch_->actor_index());
    out->set_weights_version(batch_->weights_version());
    *out->mutable_counts() = batch_->counts();
    out->set_part(part);
    out->set_last_part(part + 1 == parts);
    if (out->last_part()) {
      *out->mutable_result() = batch_->result();
      *out->mutable_resume_point() = batch_->resume_point();
    }
    const int end = std::min(length, (part + 1) * size);
    out->mutable_samples()->Reserve(end - part * size);
    for (int i = part * size; i < end; ++i) {
      out->mutable_samples()->Add(std::move(*batch_->mutable_samples(i)));
    }
  }
  return envelopes;
}

proto::Envelope SampleBatchBuilder::Finish(const OperationCounts& counts) {
  return std::move(
      FinishInParts(counts, std::numeric_limits<int>::max()).front());
}

}  // namespace ponder
