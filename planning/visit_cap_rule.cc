#include "planning/visit_cap_rule.h"

#include <algorithm>
#include <memory>

#include "common/status_macros.h"

namespace ponder {

const RuleRegistration& VisitCapRule::Registration() {
  static const auto* const registration = new RuleRegistration{
      .name = "visit_cap",
      .summary = "--n_mcts minus the visits the tree kept",
      .options = {{"visit_cap_min",
                   "--planning=visit_cap: the fewest new traces a step runs "
                   "however many visits its tree kept.",
                   Field(&PlanningOptions::visit_cap_min, AtLeast(1))}},
      .max_traces =
          [](const PlanningOptions& options, int n_mcts) {
            return std::max(options.visit_cap_min, n_mcts);
          },
      .make =
          [](const PlanningOptions& options, int n_mcts) {
            return std::make_unique<VisitCapRule>(n_mcts, options.visit_cap_min);
          }};
  return *registration;
}

absl::StatusOr<StepPlan> VisitCapRule::PlanStep(const StepContext& context,
                                                RootSearch* search) {
  const int traces = std::max(min_, n_mcts_ - search->reused_visits());
  PONDER_RETURN_IF_ERROR(search->Run(traces).status());
  return StepPlan();
}

}  // namespace ponder
