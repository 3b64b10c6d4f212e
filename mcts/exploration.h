// The exploration constant c of the search, decayed over real steps.
//
// The paper's code decays c linearly in the total number of real steps taken
// so far (not in time), then holds it. Its values per environment are in
// experiment/paper_defaults.h.
//
//   ExplorationSchedule schedule{0.8, 0.05, 500};
//   double c = schedule.At(total_real_steps);  // 0.8 at 0, 0.05 from 500 on
#ifndef PONDER_MCTS_EXPLORATION_H_
#define PONDER_MCTS_EXPLORATION_H_

#include <cstdint>

#include "absl/status/status.h"

namespace ponder {

struct ExplorationSchedule {
  double start = 1.0;       // c at step 0
  double end = 1.0;         // c from decay_steps on
  int64_t decay_steps = 0;  // length of the linear ramp; <= 0 means `end`

  double At(int64_t total_real_steps) const;
  // Finite start and end, non-negative: otherwise InvalidArgument.
  absl::Status Validate() const;
};

}  // namespace ponder

#endif  // PONDER_MCTS_EXPLORATION_H_
