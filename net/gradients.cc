#include "net/gradients.h"

#include <algorithm>
#include <cmath>

#include "Eigen/Core"
#include "net/activation.h"
#include "net/dense.h"

namespace ponder {
namespace {

using MatrixMap = Eigen::Map<Eigen::MatrixXf>;
using VectorMap = Eigen::Map<Eigen::VectorXf>;
using ConstMatrixMap = Eigen::Map<const Eigen::MatrixXf>;
using ConstVectorMap = Eigen::Map<const Eigen::VectorXf>;

void Reserve(AlignedFloats& buffer, size_t size) {
  if (buffer.size() < size) buffer.resize(size);
}

}  // namespace

LossGradient::LossGradient(const NetworkOptions& options,
                           float value_loss_weight)
    : layout_(Layout::For(options)),
      num_actions_(options.num_actions),
      value_loss_weight_(value_loss_weight),
      activations_(layout_.layers.size() - 1) {}

LossTerms LossGradient::Compute(absl::Span<const float> parameters,
                                absl::Span<const Sample* const> batch,
                                absl::Span<float> gradient) {
  const int rows = static_cast<int>(batch.size());
  const int trunk = static_cast<int>(layout_.layers.size()) - 1;
  const DenseLayer& head = layout_.head();
  const int observation_size = layout_.layers.front().inputs;

  Reserve(inputs_, static_cast<size_t>(observation_size) * rows);
  for (int s = 0; s < rows; ++s) {
    std::copy(batch[s]->observation.begin(), batch[s]->observation.end(),
              inputs_.begin() + static_cast<size_t>(s) * observation_size);
  }

  // Forward, keeping every layer's output.
  const float* input = inputs_.data();
  for (int l = 0; l <= trunk; ++l) {
    const DenseLayer& layer = layout_.layers[l];
    AlignedFloats& out = l < trunk ? activations_[l] : head_;
    Reserve(out, static_cast<size_t>(layer.outputs) * rows);
    MatrixMap y(out.data(), layer.outputs, rows);
    MatMul(parameters.data() + layer.weights_offset, layer.outputs,
           layer.inputs, input, 1, layer.inputs, rows, y.data());
    y.colwise() +=
        ConstVectorMap(parameters.data() + layer.bias_offset, layer.outputs);
    if (l < trunk) {
      ApplyElu(y);
    }
    input = out.data();
  }

  // Loss and its gradient with respect to the head output, in place: from
  // here on head_ holds d loss / d head output.
  const int head_rows = head.outputs;
  const float inverse_rows = 1.0f / static_cast<float>(rows);
  double value_loss = 0.0;
  double policy_loss = 0.0;
  for (int s = 0; s < rows; ++s) {
    float* out = head_.data() + static_cast<size_t>(s) * head_rows;
    const std::vector<float>& target = batch[s]->policy;
    // A weight of 1 multiplies exactly, so unweighted batches train as they
    // did before weights existed.
    const double policy_weight = batch[s]->policy_weight;
    const float policy_scale = batch[s]->policy_weight * inverse_rows;
    const float value_scale = batch[s]->value_weight * inverse_rows;
    const float max_logit = *std::max_element(out, out + num_actions_);
    float sum_exp = 0.0f;
    for (int a = 0; a < num_actions_; ++a) {
      sum_exp += std::exp(out[a] - max_logit);
    }
    const float log_sum_exp = max_logit + std::log(sum_exp);
    float target_mass = 0.0f;
    for (int a = 0; a < num_actions_; ++a) {
      policy_loss -= policy_weight * target[a] * (out[a] - log_sum_exp);
      target_mass += target[a];
    }
    // d/dlogit of -sum pi log softmax = softmax * sum(pi) - pi.
    for (int a = 0; a < num_actions_; ++a) {
      const float softmax = std::exp(out[a] - log_sum_exp);
      out[a] = (softmax * target_mass - target[a]) * policy_scale;
    }
    const float error = out[num_actions_] - batch[s]->value;
    value_loss += static_cast<double>(error) * error * batch[s]->value_weight;
    out[num_actions_] = 2.0f * value_loss_weight_ * error * value_scale;
  }
  LossTerms terms;
  terms.value_loss = static_cast<float>(value_loss / rows);
  terms.policy_loss = static_cast<float>(policy_loss / rows);
  terms.loss = value_loss_weight_ * terms.value_loss + terms.policy_loss;
  if (gradient.empty()) return terms;

  // Backward. `delta` is d loss / d (layer output before the activation).
  const size_t delta_size = static_cast<size_t>(layout_.widest()) * rows;
  Reserve(delta_[0], delta_size);
  Reserve(delta_[1], delta_size);
  const float* delta = head_.data();
  for (int l = trunk; l >= 0; --l) {
    const DenseLayer& layer = layout_.layers[l];
    ConstMatrixMap d(delta, layer.outputs, rows);
    const float* layer_input =
        l > 0 ? activations_[l - 1].data() : inputs_.data();
    ConstMatrixMap x(layer_input, layer.inputs, rows);
    // dW = delta x^T.
    MatMul(delta, layer.outputs, rows, layer_input, layer.inputs, 1,
           layer.inputs, gradient.data() + layer.weights_offset);
    VectorMap(gradient.data() + layer.bias_offset, layer.outputs) =
        d.rowwise().sum();
    if (l == 0) break;
    // Through W, then through the ELU below.
    MatrixMap next(delta_[l % 2].data(), layer.inputs, rows);
    next.noalias() = ConstMatrixMap(parameters.data() + layer.weights_offset,
                                    layer.outputs, layer.inputs)
                         .transpose() *
                     d;
    next.array() *= EluDerivative(x);
    delta = next.data();
  }
  return terms;
}

}  // namespace ponder
