// The original's end-of-episode training.
//
// One shuffled pass over the whole replay buffer in minibatches of
// `batch_size`, the remainder folded into the last minibatch (37 samples give
// 16 + 21), then one more pass, shuffled the same way, over the episode just
// finished. Up to 312 + 12 updates per CartPole episode once the buffer is
// full.
//
//   std::mt19937_64 rng(seed);
//   PONDER_ASSIGN_OR_RETURN(
//       TrainingPassReport report,
//       RunEpisodeTrainingPass({}, buffer, episode_samples, &trainer, &rng));
#ifndef PONDER_LEARNER_TRAINING_PASS_H_
#define PONDER_LEARNER_TRAINING_PASS_H_

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "common/sample.h"
#include "learner/replay_buffer.h"
#include "net/trainer.h"

namespace ponder {

struct TrainingPassOptions {
  int batch_size = 16;  // the paper's minibatch; >= 1
};

struct TrainingPassReport {
  int updates = 0;      // trainer steps taken, skipped ones included
  int skipped = 0;      // of those, steps with a non-finite loss or gradient
  int64_t samples = 0;  // samples in those steps' minibatches
  int calls = 0;        // passes that trained (the original's train calls)
  // Means over the applied updates of the trainer's per-minibatch losses.
  double mean_loss = 0.0;
  double mean_value_loss = 0.0;
  double mean_policy_loss = 0.0;
};

// The minibatch sizes one pass over `count` samples uses: count / batch_size
// batches (at least one if count > 0), the last taking the remainder.
std::vector<size_t> MinibatchSizes(size_t count, int batch_size);

// Runs both passes; an empty buffer or episode contributes no update. The
// shuffles draw from `rng` (std::shuffle), so the same rng state gives the
// same minibatches. A step the trainer skips (non-finite loss or gradient)
// is counted and the pass goes on. Errors: batch_size < 1, or the trainer's
// error for a minibatch (the updates before it stay applied).
absl::StatusOr<TrainingPassReport> RunEpisodeTrainingPass(
    const TrainingPassOptions& options, const ReplayBuffer& buffer,
    absl::Span<const Sample> last_episode, Trainer* trainer,
    std::mt19937_64* rng);

}  // namespace ponder

#endif  // PONDER_LEARNER_TRAINING_PASS_H_
