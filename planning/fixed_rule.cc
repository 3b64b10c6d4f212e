#include "planning/fixed_rule.h"

#include <memory>

#include "common/status_macros.h"

namespace ponder {

const RuleRegistration& FixedRule::Registration() {
  static const auto* const registration =
      new RuleRegistration{.name = "fixed",
                           .summary = "--n_mcts every step",
                           .make = [](const PlanningOptions&, int n_mcts) {
                             return std::make_unique<FixedRule>(n_mcts);
                           }};
  return *registration;
}

absl::StatusOr<StepPlan> FixedRule::PlanStep(const StepContext& context,
                                             RootSearch* search) {
  PONDER_RETURN_IF_ERROR(search->Run(n_mcts_).status());
  return StepPlan();
}

}  // namespace ponder
