#include "net/network.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "Eigen/Core"
#include "absl/strings/str_cat.h"
#include "net/activation.h"
#include "net/dense.h"

namespace ponder {
namespace {

using MatrixMap = Eigen::Map<Eigen::MatrixXf>;
using ConstMatrixMap = Eigen::Map<const Eigen::MatrixXf>;
using ConstVectorMap = Eigen::Map<const Eigen::VectorXf>;

void FillNaN(absl::Span<float> out) {
  std::fill(out.begin(), out.end(), std::numeric_limits<float>::quiet_NaN());
}

}  // namespace

absl::Status NetworkOptions::Validate() const {
  const std::pair<const char*, int> sizes[] = {
      {"observation_size", observation_size},
      {"num_actions", num_actions},
      {"hidden_units", hidden_units},
      {"hidden_layers", hidden_layers}};
  for (const auto& [name, value] : sizes) {
    if (value <= 0) {
      return absl::InvalidArgumentError(
          absl::StrCat("NetworkOptions.", name, " must be > 0, got ", value));
    }
  }
  return absl::OkStatus();
}

std::string NetworkOptions::ShapeString() const {
  return absl::StrCat(observation_size, "-", hidden_units, "x", hidden_layers,
                      "-", num_actions);
}

absl::StatusOr<PolicyValueNetwork> PolicyValueNetwork::Create(
    const NetworkOptions& options, uint64_t seed) {
  if (absl::Status status = options.Validate(); !status.ok()) return status;
  const Layout layout = Layout::For(options);
  AlignedFloats weights(layout.parameter_count, 0.0f);
  std::mt19937_64 rng(seed);
  for (const DenseLayer& layer : layout.layers) {
    const float scale =
        std::sqrt(6.0f / static_cast<float>(layer.inputs + layer.outputs));
    float* layer_weights = weights.data() + layer.weights_offset;
    for (size_t i = 0; i < static_cast<size_t>(layer.inputs) * layer.outputs;
         ++i) {
      const float unit = static_cast<float>(rng() >> 40) * 0x1p-24f;
      layer_weights[i] = (2.0f * unit - 1.0f) * scale;
    }
  }
  return PolicyValueNetwork(options, std::move(weights));
}

PolicyValueNetwork::PolicyValueNetwork(const NetworkOptions& options,
                                       AlignedFloats weights)
    : options_(options),
      layout_(Layout::For(options)),
      weights_(std::move(weights)) {
  parameters_.values.assign(weights_.begin(), weights_.end());
  // Room for one observation up front: the search's calls never allocate.
  for (AlignedFloats& scratch : scratch_) {
    scratch.resize(layout_.widest());
  }
}

absl::Status PolicyValueNetwork::SetParameters(const Parameters& parameters) {
  if (parameters.values.size() != layout_.parameter_count) {
    return absl::InvalidArgumentError(absl::StrCat(
        "parameters have ", parameters.values.size(), " values, network ",
        options_.ShapeString(), " needs ", layout_.parameter_count));
  }
  for (size_t i = 0; i < parameters.values.size(); ++i) {
    if (!std::isfinite(parameters.values[i])) {
      return absl::InvalidArgumentError(absl::StrCat(
          "parameter ", i, " is not finite (", parameters.values[i], ")"));
    }
  }
  weights_.assign(parameters.values.begin(), parameters.values.end());
  parameters_ = parameters;
  values_stale_ = false;
  return absl::OkStatus();
}

const Parameters& PolicyValueNetwork::parameters() const {
  if (values_stale_) {
    parameters_.values.assign(weights_.begin(), weights_.end());
    values_stale_ = false;
  }
  return parameters_;
}

absl::Span<float> PolicyValueNetwork::mutable_weights() {
  values_stale_ = true;
  return absl::MakeSpan(weights_);
}

bool PolicyValueNetwork::ShapesMatch(absl::Span<const float> observations,
                                     int batch, size_t outputs_size,
                                     size_t values_size) const {
  // A moved-from network has no weights left; it answers NaN, not garbage.
  if (batch <= 0 || weights_.size() != layout_.parameter_count) return false;
  const size_t rows = static_cast<size_t>(batch);
  return observations.size() == rows * options_.observation_size &&
         outputs_size == rows * options_.num_actions && values_size == rows;
}

const float* PolicyValueNetwork::RunForward(
    absl::Span<const float> observations, int batch) {
  const size_t needed = static_cast<size_t>(layout_.widest()) * batch;
  for (AlignedFloats& scratch : scratch_) {
    if (scratch.size() < needed) scratch.resize(needed);
  }
  const float* weights = weights_.data();
  const float* input = observations.data();
  for (size_t l = 0; l < layout_.layers.size(); ++l) {
    const DenseLayer& layer = layout_.layers[l];
    float* output = scratch_[l % 2].data();
    ConstVectorMap b(weights + layer.bias_offset, layer.outputs);
    MatMul(weights + layer.weights_offset, layer.outputs, layer.inputs, input,
           1, layer.inputs, batch, output);
    MatrixMap y(output, layer.outputs, batch);
    y.colwise() += b;
    if (l + 1 < layout_.layers.size()) ApplyElu(y);
    input = output;
  }
  return input;
}

void PolicyValueNetwork::Forward(absl::Span<const float> observations,
                                 int batch, absl::Span<float> logits,
                                 absl::Span<float> values) {
  if (!ShapesMatch(observations, batch, logits.size(), values.size())) {
    FillNaN(logits);
    FillNaN(values);
    return;
  }
  const int actions = options_.num_actions;
  const float* head = RunForward(observations, batch);
  for (int s = 0; s < batch; ++s) {
    const float* row = head + static_cast<size_t>(s) * (actions + 1);
    std::copy(row, row + actions,
              logits.data() + static_cast<size_t>(s) * actions);
    values[s] = row[actions];
  }
}

void PolicyValueNetwork::Evaluate(absl::Span<const float> observations,
                                  int batch, absl::Span<float> priors,
                                  absl::Span<float> values) {
  Forward(observations, batch, priors, values);
  // Softmax in place, each row shifted by its largest logit so exp cannot
  // overflow.
  const int actions = options_.num_actions;
  for (size_t start = 0; start + actions <= priors.size(); start += actions) {
    float* row = priors.data() + start;
    const float max_logit = *std::max_element(row, row + actions);
    float sum = 0.0f;
    for (int a = 0; a < actions; ++a) {
      row[a] = std::exp(row[a] - max_logit);
      sum += row[a];
    }
    for (int a = 0; a < actions; ++a) row[a] /= sum;
  }
}

}  // namespace ponder
