// The paper's settings that depend on the environment.
//
// The paper's code explores with a different schedule of c per environment;
// the experiment flags --c_start, --c_end and --c_decay_steps default to it.
//
//   PONDER_ASSIGN_OR_RETURN(ExplorationSchedule schedule,
//                           PaperExploration("mountaincar"));  // 5 -> 0.5
#ifndef PONDER_EXPERIMENT_PAPER_DEFAULTS_H_
#define PONDER_EXPERIMENT_PAPER_DEFAULTS_H_

#include <string_view>

#include "absl/status/statusor.h"
#include "mcts/exploration.h"

namespace ponder {

// The per-environment defaults of the paper's code: cartpole 0.8 -> 0.05 over
// 500 steps, mountaincar 5 -> 0.5 over 5000, racecar 1.0 -> 0.05 over 1500.
// Another name is InvalidArgument.
absl::StatusOr<ExplorationSchedule> PaperExploration(std::string_view env_name);

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_PAPER_DEFAULTS_H_
