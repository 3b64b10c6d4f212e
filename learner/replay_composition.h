// How much of the FIFO replay buffer comes from episodes the environment
// ended (MountainCar: reached the goal), for the per-episode diagnostics.
//
//   ReplayComposition composition(/*capacity=*/5000);
//   composition.Add(/*samples=*/200, /*terminated=*/false);
//   double share = composition.TerminatedShare();
//
// It mirrors ReplayBuffer's FIFO: samples beyond the capacity leave oldest
// first, a partly evicted episode counting with what is left of it.
#ifndef PONDER_LEARNER_REPLAY_COMPOSITION_H_
#define PONDER_LEARNER_REPLAY_COMPOSITION_H_

#include <cstdint>
#include <deque>
#include <utility>

namespace ponder {

class ReplayComposition {
 public:
  explicit ReplayComposition(int64_t capacity) : capacity_(capacity) {}

  // `samples` new samples from one episode, added in buffer order.
  void Add(int64_t samples, bool terminated);
  // Terminated episodes' share of the samples held; 0 when empty.
  double TerminatedShare() const;
  // The episodes held, oldest first, as (samples left, terminated): adding
  // them in this order to an empty composition of the same capacity restores
  // this one (learner/training_schedule.h LoadState).
  const std::deque<std::pair<int64_t, bool>>& episodes() const {
    return episodes_;
  }

 private:
  int64_t capacity_;
  int64_t held_ = 0;
  int64_t terminated_ = 0;
  std::deque<std::pair<int64_t, bool>> episodes_;  // oldest first
};

}  // namespace ponder

#endif  // PONDER_LEARNER_REPLAY_COMPOSITION_H_
