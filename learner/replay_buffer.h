// The learner's replay memory: the newest `capacity` samples, oldest first.
//
// The paper keeps a FIFO of 5000 (observation, V_hat, pi) samples, one per
// real step; adding to a full buffer drops the oldest.
//
//   ReplayBuffer buffer(5000);
//   for (StepRecord& step : episode.steps) buffer.Add(std::move(step.sample));
//   const Sample& oldest = buffer.at(0);
#ifndef PONDER_LEARNER_REPLAY_BUFFER_H_
#define PONDER_LEARNER_REPLAY_BUFFER_H_

#include <cstddef>
#include <vector>

#include "common/sample.h"

namespace ponder {

class ReplayBuffer {
 public:
  // A capacity of 0 keeps nothing.
  explicit ReplayBuffer(size_t capacity = 5000);

  void Add(Sample sample);
  size_t size() const { return size_; }
  size_t capacity() const { return capacity_; }
  // The i-th oldest sample held; requires i < size().
  const Sample& at(size_t i) const;

 private:
  size_t capacity_;
  size_t size_ = 0;
  size_t oldest_ = 0;  // slot of at(0) in ring_
  std::vector<Sample> ring_;
};

}  // namespace ponder

#endif  // PONDER_LEARNER_REPLAY_BUFFER_H_
