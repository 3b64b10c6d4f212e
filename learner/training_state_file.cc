#include "learner/training_state_file.h"

#include <cmath>
#include <cstddef>

#include "absl/strings/str_cat.h"
#include "common/checksum.h"
#include "common/file_util.h"
#include "common/status_macros.h"

namespace ponder {
namespace {

bool AllFinite(const google::protobuf::RepeatedField<float>& values) {
  for (float value : values) {
    if (!std::isfinite(value)) return false;
  }
  return true;
}

// NaN is not one.
bool AllLossWeights(const google::protobuf::RepeatedField<float>& weights) {
  for (float weight : weights) {
    if (!(weight >= 0.0f && weight <= 1.0f)) return false;
  }
  return true;
}

}  // namespace

absl::Status WriteTrainingState(const std::string& path,
                                const proto::TrainingState& state) {
  proto::TrainingStateFile file;
  file.set_format(proto::TRAINING_STATE_FORMAT_CURRENT);
  if (!state.SerializeToString(file.mutable_body())) {
    return absl::InternalError(
        absl::StrCat("cannot serialise the training state for ", path));
  }
  file.set_checksum(Checksum64(file.body()));
  return WriteFileAtomically(path, file.SerializeAsString());
}

absl::StatusOr<proto::TrainingState> ReadTrainingState(
    const std::string& path) {
  PONDER_ASSIGN_OR_RETURN(std::string bytes, ReadFile(path));
  proto::TrainingStateFile file;
  // A file cut short before its format field parses as format 0.
  if (!file.ParseFromString(bytes) ||
      file.format() == proto::TRAINING_STATE_FORMAT_UNSPECIFIED) {
    return absl::DataLossError(
        absl::StrCat(path, " is not a Ponder training state, or is truncated (",
                     bytes.size(), " bytes)"));
  }
  if (file.format() != proto::TRAINING_STATE_FORMAT_CURRENT) {
    return absl::DataLossError(absl::StrCat(
        "training state ", path, " has format version ",
        static_cast<int>(file.format()), ", this build reads only version ",
        static_cast<int>(proto::TRAINING_STATE_FORMAT_CURRENT)));
  }
  if (Checksum64(file.body()) != file.checksum()) {
    return absl::DataLossError(
        absl::StrCat("training state ", path,
                     " is truncated or corrupt: its checksum does not match"));
  }
  proto::TrainingState state;
  if (!state.ParseFromString(file.body())) {
    return absl::DataLossError(absl::StrCat("training state ", path,
                                            " has a body that does not parse"));
  }
  return state;
}

void AppendSample(const Sample& sample, proto::SampleBlock* block) {
  block->mutable_observations()->Add(sample.observation.begin(),
                                     sample.observation.end());
  block->mutable_policies()->Add(sample.policy.begin(), sample.policy.end());
  block->add_values(sample.value);
  // A block of unweighted samples keeps its weights empty, so a run that
  // never weights writes the file it wrote before they existed; the first
  // weighted sample fills in the ones before it.
  const bool weighted = block->policy_weights_size() > 0 ||
                        sample.policy_weight != 1.0f ||
                        sample.value_weight != 1.0f;
  if (!weighted) return;
  const int earlier = block->values_size() - 1;
  if (block->policy_weights_size() == 0) {
    block->mutable_policy_weights()->Resize(earlier, 1.0f);
    block->mutable_value_weights()->Resize(earlier, 1.0f);
  }
  block->add_policy_weights(sample.policy_weight);
  block->add_value_weights(sample.value_weight);
}

absl::StatusOr<std::vector<Sample>> SamplesFromBlock(
    const proto::SampleBlock& block, int observation_size, int num_actions,
    const std::string& what) {
  const size_t count = static_cast<size_t>(block.values_size());
  const size_t observations = static_cast<size_t>(observation_size);
  const size_t actions = static_cast<size_t>(num_actions);
  if (static_cast<size_t>(block.observations_size()) != count * observations ||
      static_cast<size_t>(block.policies_size()) != count * actions) {
    return absl::DataLossError(absl::StrCat(
        what, " holds ", count, " samples with ", block.observations_size(),
        " observation values and ", block.policies_size(),
        " policy entries; the network takes ", observation_size,
        " observations and has ", num_actions, " actions per sample"));
  }
  if (!AllFinite(block.observations()) || !AllFinite(block.policies()) ||
      !AllFinite(block.values())) {
    return absl::DataLossError(
        absl::StrCat(what, " holds a sample that is not finite"));
  }
  const bool weighted = block.policy_weights_size() > 0;
  if ((weighted || block.value_weights_size() > 0) &&
      (static_cast<size_t>(block.policy_weights_size()) != count ||
       static_cast<size_t>(block.value_weights_size()) != count)) {
    return absl::DataLossError(absl::StrCat(
        what, " holds ", count, " samples with ", block.policy_weights_size(),
        " policy weights and ", block.value_weights_size(),
        " value weights; a block has none or one each per sample"));
  }
  if (!AllLossWeights(block.policy_weights()) ||
      !AllLossWeights(block.value_weights())) {
    return absl::DataLossError(
        absl::StrCat(what, " holds a loss weight outside [0, 1]"));
  }
  std::vector<Sample> samples(count);
  for (size_t i = 0; i < count; ++i) {
    const float* observation = block.observations().data() + i * observations;
    const float* policy = block.policies().data() + i * actions;
    samples[i].observation.assign(observation, observation + observations);
    samples[i].policy.assign(policy, policy + actions);
    samples[i].value = block.values(static_cast<int>(i));
    if (weighted) {
      samples[i].policy_weight = block.policy_weights(static_cast<int>(i));
      samples[i].value_weight = block.value_weights(static_cast<int>(i));
    }
  }
  return samples;
}

}  // namespace ponder
