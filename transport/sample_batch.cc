#include "transport/sample_batch.h"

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
  traces_ += traces;
}

proto::Envelope SampleBatchBuilder::Finish(const OperationCounts& counts) {
  const int length = batch_->samples_size();
  batch_->mutable_result()->set_length(length);
  batch_->mutable_result()->set_traces_per_step(
      length > 0 ? static_cast<double>(traces_) / length : 0.0);
  ToProto(counts, batch_->mutable_counts());
  return std::move(envelope_);
}

}  // namespace ponder
