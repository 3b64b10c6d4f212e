// The planning rule a run's settings name (planning/planning_options.h), for
// the actor and the local agent to hand their episode player.
//
//   PONDER_ASSIGN_OR_RETURN(
//       std::unique_ptr<PlanningBudget> budget,
//       MakePlanningBudget(config.planning, config.n_mcts, num_actions));
#ifndef PONDER_PLANNING_PLANNING_RULES_H_
#define PONDER_PLANNING_PLANNING_RULES_H_

#include <memory>

#include "absl/status/statusor.h"
#include "planning/planning_budget.h"
#include "planning/planning_options.h"

namespace ponder {

// The rule of `options` with a target mean (or, for fixed, exact count) of
// `n_bar` traces per step in a task of `num_actions` actions.
// InvalidArgument for settings out of range (naming the setting).
absl::StatusOr<std::unique_ptr<PlanningBudget>> MakePlanningBudget(
    const PlanningOptions& options, int n_bar, int num_actions);

}  // namespace ponder

#endif  // PONDER_PLANNING_PLANNING_RULES_H_
