// Trains a PolicyValueNetwork on search targets with Adam.
//
// Loss per minibatch: value_loss_weight * mean(w_v * (V - V_hat)^2)
//                     + mean(w_p * cross_entropy(pi_target, softmax(logits))),
// with each sample's loss weights w_p, w_v (common/sample.h; 1 unless a
// planning rule set them) and the means over the batch size
// (net/gradients.h LossTerms),
// gradients clipped to a global norm (TensorFlow's clip_by_global_norm), then
// one Adam step (TensorFlow 1's AdamOptimizer: epsilon is added to sqrt(v)
// and the bias correction is folded into the step size).
//
//   Trainer trainer(TrainerOptions(), &network);
//   std::vector<const Sample*> batch = ...;  // 16 samples
//   PONDER_ASSIGN_OR_RETURN(UpdateReport report, trainer.Update(batch));
//   PONDER_RETURN_IF_ERROR(trainer.SaveCheckpoint(run_dir + "/net.ckpt"));
//
// The trainer updates the network's parameters in place and bumps their
// version. It holds a pointer: the network must outlive it and stay where it
// is (do not move it). Like the network it is not thread-safe. Same network
// seed and same batches give a bit-identical trajectory on the same build.
#ifndef PONDER_NET_TRAINER_H_
#define PONDER_NET_TRAINER_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "common/sample.h"
#include "net/checkpoint.h"
#include "net/gradients.h"
#include "net/network.h"

namespace ponder {

struct TrainerOptions {
  float learning_rate = 1e-3f;     // the paper's
  float adam_beta1 = 0.9f;         // TensorFlow's default
  float adam_beta2 = 0.999f;       // TensorFlow's default
  float adam_epsilon = 1e-5f;      // the paper's
  float max_global_norm = 2.0f;    // the paper's; clipping threshold
  float value_loss_weight = 0.5f;  // the paper's 0.5 * MSE

  absl::Status Validate() const;
};

struct UpdateReport {
  float loss = 0.0f;           // value_loss_weight * value_loss + policy_loss
  float value_loss = 0.0f;     // mean(w_v * (V - V_hat)^2)
  float policy_loss = 0.0f;    // mean(w_p * cross-entropy)
  float gradient_norm = 0.0f;  // global norm before clipping
  // The loss or gradient was not finite (a sample too large for float
  // arithmetic): the step left parameters and Adam state untouched.
  bool skipped = false;
};

class Trainer {
 public:
  // `network` (not null) must outlive the trainer. Invalid options make
  // every Update and LoadCheckpoint return the validation error.
  Trainer(const TrainerOptions& options, PolicyValueNetwork* network);

  // One Adam step on the minibatch, computed on the parameters before the
  // step. Each sample needs observation_size() observations, num_actions()
  // policy entries (non-negative), loss weights in [0, 1] and everything
  // finite; otherwise
  // InvalidArgument naming the sample and nothing changes. Empty batch is
  // InvalidArgument too. Finite samples can still overflow the loss or its
  // gradient; that step is skipped (report.skipped), not an error, so one
  // bad minibatch never stops training.
  absl::StatusOr<UpdateReport> Update(absl::Span<const Sample* const> batch);

  // The loss on a minibatch without training (same validation).
  absl::StatusOr<UpdateReport> Evaluate(
      absl::Span<const Sample* const> batch);

  int64_t steps() const { return steps_; }
  const TrainerOptions& options() const { return options_; }

  // Parameters, their version and the Adam state (m, v, step count) in the
  // format of net/checkpoint.h, written atomically (temporary file + rename).
  absl::Status SaveCheckpoint(const std::string& path) const;
  // A checkpoint of another shape, a corrupt or truncated file is an error
  // naming the problem; the network and optimizer are then untouched.
  absl::Status LoadCheckpoint(const std::string& path);
  // The same state in memory, for files that embed it
  // (learner/training_schedule.h SaveState); RestoreCheckpoint checks as
  // LoadCheckpoint does, `path` naming the checkpoint's origin in errors.
  Checkpoint ToCheckpoint() const;
  absl::Status RestoreCheckpoint(const Checkpoint& checkpoint,
                                 const std::string& path);

 private:
  absl::Status ValidateBatch(absl::Span<const Sample* const> batch) const;

  TrainerOptions options_;
  absl::Status options_status_;
  PolicyValueNetwork* network_;
  LossGradient loss_gradient_;
  AlignedFloats gradient_;
  AlignedFloats adam_m_;
  AlignedFloats adam_v_;
  int64_t steps_ = 0;
};

}  // namespace ponder

#endif  // PONDER_NET_TRAINER_H_
