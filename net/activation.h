// The trunk's ELU activation, shared by the forward pass and backprop.
//
//   ApplyElu(layer_output);                  // in place
//   delta.array() *= EluDerivative(output);  // from the ELU's output
#ifndef PONDER_NET_ACTIVATION_H_
#define PONDER_NET_ACTIVATION_H_

#include "Eigen/Core"

namespace ponder {

// ELU(x) = x for x > 0, exp(x) - 1 otherwise (alpha = 1; TensorFlow's
// formula). Written as max(x, 0) + (exp(min(x, 0)) - 1), which is exact on
// both sides and, unlike a select, vectorised by Eigen; exp - 1 rather than
// expm1 because Eigen's packet expm1 costs several times more (it goes
// through a log).
inline void ApplyElu(Eigen::Map<Eigen::MatrixXf> y) {
  y.array() =
      y.array().cwiseMax(0.0f) + (y.array().cwiseMin(0.0f).exp() - 1.0f);
}

// d ELU / dx from the ELU's output y: 1 for x > 0 and exp(x) = y + 1
// otherwise, i.e. min(y, 0) + 1 (TensorFlow's EluGrad).
inline auto EluDerivative(const Eigen::Map<const Eigen::MatrixXf>& y) {
  return y.array().cwiseMin(0.0f) + 1.0f;
}

}  // namespace ponder

#endif  // PONDER_NET_ACTIVATION_H_
