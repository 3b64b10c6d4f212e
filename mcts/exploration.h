// The exploration constant c of the search, decayed over real steps.
//
// The paper's code decays c linearly in the total number of real steps taken
// so far (not in time), then holds it:
//
//   PONDER_ASSIGN_OR_RETURN(ExplorationSchedule schedule,
//                           PaperExploration("cartpole"));
//   double c = schedule.At(total_real_steps);  // 0.8 at 0, 0.05 from 500 on
#ifndef PONDER_MCTS_EXPLORATION_H_
#define PONDER_MCTS_EXPLORATION_H_

#include <cstdint>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace ponder {

struct ExplorationSchedule {
  double start = 1.0;       // c at step 0
  double end = 1.0;         // c from decay_steps on
  int64_t decay_steps = 0;  // length of the linear ramp; <= 0 means `end`

  double At(int64_t total_real_steps) const;
  // Finite start and end, non-negative: otherwise InvalidArgument.
  absl::Status Validate() const;
};

// The per-environment defaults of the paper's code: cartpole 0.8 -> 0.05 over
// 500 steps, mountaincar 5 -> 0.5 over 5000, racecar 1.0 -> 0.05 over 1500.
// Another name is InvalidArgument.
absl::StatusOr<ExplorationSchedule> PaperExploration(std::string_view env_name);

}  // namespace ponder

#endif  // PONDER_MCTS_EXPLORATION_H_
