// The policy/value network: observation -> ELU MLP -> policy logits + value.
//
// A fully connected trunk of `hidden_layers` layers of `hidden_units` ELU
// units (the paper: 2 x 256) with two linear heads on top: one logit per
// action (softmax gives the priors) and one scalar value. Float32 throughout.
//
//   PONDER_ASSIGN_OR_RETURN(
//       PolicyValueNetwork net,
//       PolicyValueNetwork::Create({.observation_size = 4, .num_actions = 2},
//                                  /*seed=*/1));
//   float priors[2], value;
//   net.Evaluate(observation, 1, priors, absl::MakeSpan(&value, 1));
//
// Parameter layout (Parameters::values), layer by layer from the input, each
// layer as its weight matrix W then its bias b:
//   trunk layer l (l = 0 .. hidden_layers-1): W_l is hidden_units x in_l
//     (in_0 = observation_size, otherwise hidden_units), b_l is hidden_units;
//   head: W_h is (num_actions + 1) x hidden_units, b_h is num_actions + 1.
//     Rows 0 .. num_actions-1 are the policy logits, row num_actions is the
//     value.
// Matrices are column-major: W(o, i) is at offset o + i * outputs. A layer
// computes y = W x + b; the trunk applies ELU (alpha = 1, net/activation.h)
// after each layer.
// Initialisation: W ~ Uniform(-s, s) with s = sqrt(6 / (in + out)) (Glorot
// uniform, TensorFlow's dense default), b = 0, drawn from std::mt19937_64
// seeded with `seed` in layout order (the 24 high bits of each draw make the
// float in [0, 1), so the draws do not depend on the standard library).
//
// Not thread-safe: forward passes use scratch buffers inside the network (so
// the single-observation forward does not allocate). Use one network per
// thread. Copyable and movable; moves and copies keep no pointers into the
// other object, and a moved-from network answers every Forward/Evaluate with
// NaN (as for a shape mismatch) until it is assigned again.
#ifndef PONDER_NET_NETWORK_H_
#define PONDER_NET_NETWORK_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "net/evaluator.h"
#include "net/layout.h"
#include "net/parameters.h"

namespace ponder {

struct NetworkOptions {
  int observation_size = 0;  // required, > 0
  int num_actions = 0;       // required, > 0
  int hidden_units = 256;    // the paper's width
  int hidden_layers = 2;     // the paper: two ELU layers; >= 1

  absl::Status Validate() const;
  // "4-256x2-2": observation size, hidden units x layers, actions.
  std::string ShapeString() const;
  bool operator==(const NetworkOptions&) const = default;
};

class PolicyValueNetwork final : public Evaluator {
 public:
  // Deterministic initialisation (see above).
  static absl::StatusOr<PolicyValueNetwork> Create(
      const NetworkOptions& options, uint64_t seed);

  int observation_size() const override { return options_.observation_size; }
  int num_actions() const override { return options_.num_actions; }
  const NetworkOptions& options() const { return options_; }
  const Layout& layout() const { return layout_; }
  size_t parameter_count() const { return layout_.parameter_count; }
  // A copy of the weights and their version, refreshed on demand after
  // updates.
  const Parameters& parameters() const;

  // Replaces the weights and the version. A buffer of the wrong size or with
  // a non-finite value is InvalidArgument and leaves the network untouched.
  absl::Status SetParameters(const Parameters& parameters);

  // Evaluator: `batch` rows of priors (softmax of the logits, each row sums
  // to 1) and `batch` values. Span sizes must be batch * observation_size(),
  // batch * num_actions() and batch; on a mismatch (a caller bug) the outputs
  // are filled with NaN and nothing outside the spans is touched.
  void Evaluate(absl::Span<const float> observations, int batch,
                absl::Span<float> priors, absl::Span<float> values) override;

  // Raw logits (batch rows of num_actions()) and values; same shape rules.
  void Forward(absl::Span<const float> observations, int batch,
               absl::Span<float> logits, absl::Span<float> values);

 private:
  friend class Trainer;

  PolicyValueNetwork(const NetworkOptions& options, AlignedFloats weights);
  // For the trainer: the weights to update in place, which makes
  // parameters() stale until it is next called, and the version bump.
  absl::Span<float> mutable_weights();
  void BumpVersion() { ++parameters_.version; }
  // Runs the trunk and head; returns the head output, (num_actions + 1) x
  // batch column-major inside scratch_, valid until the next call.
  const float* RunForward(absl::Span<const float> observations, int batch);
  // Whether the spans of a Forward/Evaluate call have the documented sizes.
  bool ShapesMatch(absl::Span<const float> observations, int batch,
                   size_t outputs_size, size_t values_size) const;

  NetworkOptions options_;
  Layout layout_;
  // What forward passes read (aligned, see net/layout.h).
  AlignedFloats weights_;
  // parameters_.version is the version; its values mirror weights_ unless
  // values_stale_.
  mutable Parameters parameters_;
  mutable bool values_stale_ = false;
  // Ping-pong activations, widest() floats per sample; grown only when a
  // larger batch arrives, so a steady batch size never allocates.
  AlignedFloats scratch_[2];
};

}  // namespace ponder

#endif  // PONDER_NET_NETWORK_H_
