#include "net/trainer.h"

#include <cmath>
#include <utility>

#include "Eigen/Core"
#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "net/checkpoint.h"

namespace ponder {
namespace {

using ArrayMap = Eigen::Map<Eigen::ArrayXf>;

bool AllFinite(const std::vector<float>& values) {
  for (float value : values) {
    if (!std::isfinite(value)) return false;
  }
  return true;
}

}  // namespace

absl::Status TrainerOptions::Validate() const {
  if (!(learning_rate > 0.0f) || !std::isfinite(learning_rate)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "TrainerOptions.learning_rate must be finite and > 0, got ",
        learning_rate));
  }
  if (!(adam_beta1 >= 0.0f && adam_beta1 < 1.0f)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "TrainerOptions.adam_beta1 must be in [0, 1), got ", adam_beta1));
  }
  if (!(adam_beta2 >= 0.0f && adam_beta2 < 1.0f)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "TrainerOptions.adam_beta2 must be in [0, 1), got ", adam_beta2));
  }
  if (!(adam_epsilon > 0.0f) || !std::isfinite(adam_epsilon)) {
    return absl::InvalidArgumentError(
        absl::StrCat("TrainerOptions.adam_epsilon must be finite and > 0, got ",
                     adam_epsilon));
  }
  if (!(max_global_norm > 0.0f)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "TrainerOptions.max_global_norm must be > 0, got ", max_global_norm));
  }
  if (!(value_loss_weight >= 0.0f) || !std::isfinite(value_loss_weight)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "TrainerOptions.value_loss_weight must be finite and >= 0, got ",
        value_loss_weight));
  }
  return absl::OkStatus();
}

Trainer::Trainer(const TrainerOptions& options, PolicyValueNetwork* network)
    : options_(options),
      options_status_(options.Validate()),
      network_(network),
      loss_gradient_(network->options(), options.value_loss_weight),
      gradient_(network->parameter_count(), 0.0f),
      adam_m_(network->parameter_count(), 0.0f),
      adam_v_(network->parameter_count(), 0.0f) {}

absl::Status Trainer::ValidateBatch(
    absl::Span<const Sample* const> batch) const {
  PONDER_RETURN_IF_ERROR(options_status_);
  if (batch.empty()) return absl::InvalidArgumentError("empty training batch");
  const size_t observation_size = network_->observation_size();
  const size_t num_actions = network_->num_actions();
  for (size_t s = 0; s < batch.size(); ++s) {
    const Sample* sample = batch[s];
    if (sample == nullptr) {
      return absl::InvalidArgumentError(
          absl::StrCat("training sample ", s, " is null"));
    }
    if (sample->observation.size() != observation_size) {
      return absl::InvalidArgumentError(absl::StrCat(
          "training sample ", s, " has ", sample->observation.size(),
          " observation values, the network takes ", observation_size));
    }
    if (sample->policy.size() != num_actions) {
      return absl::InvalidArgumentError(absl::StrCat(
          "training sample ", s, " has ", sample->policy.size(),
          " policy entries, the network has ", num_actions, " actions"));
    }
    if (!AllFinite(sample->observation) || !std::isfinite(sample->value)) {
      return absl::InvalidArgumentError(absl::StrCat(
          "training sample ", s, " has a non-finite observation or value"));
    }
    if (!(sample->policy_weight >= 0.0f && sample->policy_weight <= 1.0f) ||
        !(sample->value_weight >= 0.0f && sample->value_weight <= 1.0f)) {
      return absl::InvalidArgumentError(absl::StrCat(
          "training sample ", s, " has loss weights ", sample->policy_weight,
          " and ", sample->value_weight, "; both must be in [0, 1]"));
    }
    for (float p : sample->policy) {
      if (!(p >= 0.0f) || !std::isfinite(p)) {
        return absl::InvalidArgumentError(absl::StrCat(
            "training sample ", s,
            " has a policy entry that is negative or not finite (", p, ")"));
      }
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<UpdateReport> Trainer::Evaluate(
    absl::Span<const Sample* const> batch) {
  PONDER_RETURN_IF_ERROR(ValidateBatch(batch));
  const LossTerms terms = loss_gradient_.Compute(network_->weights_, batch, {});
  return UpdateReport{terms.loss, terms.value_loss, terms.policy_loss, 0.0f};
}

absl::StatusOr<UpdateReport> Trainer::Update(
    absl::Span<const Sample* const> batch) {
  PONDER_RETURN_IF_ERROR(ValidateBatch(batch));
  const LossTerms terms = loss_gradient_.Compute(network_->weights_, batch,
                                                 absl::MakeSpan(gradient_));
  const size_t count = gradient_.size();
  ArrayMap gradient(gradient_.data(), count);
  const float norm = std::sqrt(gradient.matrix().squaredNorm());
  if (!std::isfinite(norm) || !std::isfinite(terms.loss)) {
    return UpdateReport{terms.loss, terms.value_loss, terms.policy_loss,
                           norm, /*skipped=*/true};
  }
  // TensorFlow's clip_by_global_norm: g * clip / max(norm, clip).
  if (norm > options_.max_global_norm) {
    gradient *= options_.max_global_norm / norm;
  }

  ++steps_;
  const double t = static_cast<double>(steps_);
  const float step_size = static_cast<float>(
      options_.learning_rate *
      std::sqrt(1.0 - std::pow(static_cast<double>(options_.adam_beta2), t)) /
      (1.0 - std::pow(static_cast<double>(options_.adam_beta1), t)));
  ArrayMap m(adam_m_.data(), count);
  ArrayMap v(adam_v_.data(), count);
  ArrayMap theta(network_->mutable_weights().data(), count);
  m = options_.adam_beta1 * m + (1.0f - options_.adam_beta1) * gradient;
  v = options_.adam_beta2 * v +
      (1.0f - options_.adam_beta2) * gradient.square();
  theta -= step_size * m / (v.sqrt() + options_.adam_epsilon);
  network_->BumpVersion();
  return UpdateReport{terms.loss, terms.value_loss, terms.policy_loss, norm};
}

absl::Status Trainer::SaveCheckpoint(const std::string& path) const {
  return WriteCheckpoint(path, ToCheckpoint());
}

absl::Status Trainer::LoadCheckpoint(const std::string& path) {
  PONDER_RETURN_IF_ERROR(options_status_);
  PONDER_ASSIGN_OR_RETURN(Checkpoint checkpoint, ReadCheckpoint(path));
  return RestoreCheckpoint(checkpoint, path);
}

Checkpoint Trainer::ToCheckpoint() const {
  Checkpoint checkpoint;
  checkpoint.shape = network_->options();
  checkpoint.parameters = network_->parameters();
  checkpoint.adam_m.assign(adam_m_.begin(), adam_m_.end());
  checkpoint.adam_v.assign(adam_v_.begin(), adam_v_.end());
  checkpoint.adam_step = steps_;
  return checkpoint;
}

absl::Status Trainer::RestoreCheckpoint(const Checkpoint& checkpoint,
                                        const std::string& path) {
  PONDER_RETURN_IF_ERROR(options_status_);
  if (!(checkpoint.shape == network_->options())) {
    return absl::InvalidArgumentError(
        absl::StrCat("checkpoint ", path, " is for a network of shape ",
                     checkpoint.shape.ShapeString(), ", this network is ",
                     network_->options().ShapeString()));
  }
  if (checkpoint.adam_m.size() != network_->parameter_count() ||
      checkpoint.adam_v.size() != network_->parameter_count()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "checkpoint ", path, " has ", checkpoint.adam_m.size(), " and ",
        checkpoint.adam_v.size(), " Adam moments, the network has ",
        network_->parameter_count(), " parameters"));
  }
  if (checkpoint.adam_step < 0 || !AllFinite(checkpoint.adam_m) ||
      !AllFinite(checkpoint.adam_v)) {
    return absl::DataLossError(
        absl::StrCat("checkpoint ", path, " has an invalid Adam state"));
  }
  for (float second_moment : checkpoint.adam_v) {
    if (second_moment < 0.0f) {
      return absl::DataLossError(absl::StrCat(
          "checkpoint ", path, " has a negative Adam second moment"));
    }
  }
  PONDER_RETURN_IF_ERROR(network_->SetParameters(checkpoint.parameters));
  adam_m_.assign(checkpoint.adam_m.begin(), checkpoint.adam_m.end());
  adam_v_.assign(checkpoint.adam_v.begin(), checkpoint.adam_v.end());
  steps_ = checkpoint.adam_step;
  return absl::OkStatus();
}

}  // namespace ponder
