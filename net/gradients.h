// The training loss of a policy/value network and its exact gradient.
//
// Backpropagation through the layout of net/layout.h, over a flat parameter
// buffer, so the trainer can step any buffer and tests can compare against
// finite differences on perturbed copies.
//
//   LossGradient lg(network.options(), /*value_loss_weight=*/0.5f);
//   LossTerms terms = lg.Compute(params, batch, absl::MakeSpan(gradient));
#ifndef PONDER_NET_GRADIENTS_H_
#define PONDER_NET_GRADIENTS_H_

#include <vector>

#include "absl/types/span.h"
#include "common/sample.h"
#include "net/layout.h"
#include "net/network.h"

namespace ponder {

// Means over the B samples of a batch, each sample's term times its loss
// weight (common/sample.h) and the sum divided by B, not by the sum of the
// weights (as KataGo): a weight-0 sample adds nothing and takes nothing away
// from the others' share, so the step size of the rest does not grow with
// the share of weight-0 samples, and a batch of weight 0 is a zero step.
struct LossTerms {
  float loss = 0.0f;  // value_loss_weight * value_loss + policy_loss
  // sum_s value_weight_s * (V_s - V_hat_s)^2 / B
  float value_loss = 0.0f;
  // sum_s policy_weight_s * -sum_a pi_s(a) log softmax(logits_s)(a) / B
  float policy_loss = 0.0f;
};

class LossGradient {
 public:
  LossGradient(const NetworkOptions& options, float value_loss_weight);

  // Loss of `parameters` (layout of `options`) on `batch`, and, when
  // `gradient` is non-empty, d loss / d parameters written into it (size
  // parameter_count). Samples must already be validated (sizes, finiteness).
  LossTerms Compute(absl::Span<const float> parameters,
                    absl::Span<const Sample* const> batch,
                    absl::Span<float> gradient);

 private:
  Layout layout_;
  int num_actions_;
  float value_loss_weight_;
  // The batch's observations, each trunk layer's ELU output (its derivative
  // is recovered from it), the head output and the backpropagated error;
  // resized only when the batch grows.
  AlignedFloats inputs_;
  std::vector<AlignedFloats> activations_;
  AlignedFloats head_;
  AlignedFloats delta_[2];
};

}  // namespace ponder

#endif  // PONDER_NET_GRADIENTS_H_
