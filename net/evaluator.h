// What the tree search asks of a policy/value function.
//
// An Evaluator maps a batch of observations to prior probabilities over
// actions and scalar values. The search evaluates one leaf at a time today;
// the batched signature lets an actor evaluate leaves of many trees in one
// call later without changing this interface.
//
//   std::vector<float> priors(batch * evaluator.num_actions());
//   std::vector<float> values(batch);
//   evaluator.Evaluate(observations, batch, absl::MakeSpan(priors),
//                      absl::MakeSpan(values));
#ifndef PONDER_NET_EVALUATOR_H_
#define PONDER_NET_EVALUATOR_H_

#include "absl/types/span.h"

namespace ponder {

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  virtual int observation_size() const = 0;
  virtual int num_actions() const = 0;
  // `observations` holds `batch` rows of observation_size() values, row-major.
  // Writes `batch` rows of num_actions() probabilities (each row sums to 1)
  // into `priors` and `batch` values into `values`.
  virtual void Evaluate(absl::Span<const float> observations, int batch,
                        absl::Span<float> priors, absl::Span<float> values) = 0;
};

// Uniform priors and zero values: search guided by nothing but the model.
class UniformEvaluator final : public Evaluator {
 public:
  UniformEvaluator(int observation_size, int num_actions)
      : observation_size_(observation_size), num_actions_(num_actions) {}
  int observation_size() const override { return observation_size_; }
  int num_actions() const override { return num_actions_; }
  void Evaluate(absl::Span<const float> observations, int batch,
                absl::Span<float> priors, absl::Span<float> values) override {
    for (int i = 0; i < batch * num_actions_; ++i) {
      priors[i] = 1.0f / static_cast<float>(num_actions_);
    }
    for (int i = 0; i < batch; ++i) values[i] = 0.0f;
  }

 private:
  int observation_size_;
  int num_actions_;
};

}  // namespace ponder

#endif  // PONDER_NET_EVALUATOR_H_
