#include "learner/replay_buffer.h"

#include <utility>

namespace ponder {

ReplayBuffer::ReplayBuffer(size_t capacity) : capacity_(capacity) {}

void ReplayBuffer::Add(Sample sample) {
  if (capacity_ == 0) return;
  if (ring_.size() < capacity_) {
    ring_.push_back(std::move(sample));
    ++size_;
    return;
  }
  // Full: the new sample takes the oldest one's slot.
  ring_[oldest_] = std::move(sample);
  oldest_ = (oldest_ + 1) % capacity_;
}

const Sample& ReplayBuffer::at(size_t i) const {
  return ring_[(oldest_ + i) % capacity_];
}

}  // namespace ponder
