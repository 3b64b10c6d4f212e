#include "planning/visit_cap_rule.h"

#include <algorithm>

#include "common/status_macros.h"

namespace ponder {

absl::StatusOr<StepPlan> VisitCapRule::PlanStep(const BudgetContext& context,
                                                RootSearch* search) {
  const int traces = std::max(min_, n_bar_ - search->reused_visits());
  PONDER_RETURN_IF_ERROR(search->Run(traces).status());
  return StepPlan();
}

}  // namespace ponder
