// `--planning=fixed`, the paper's: the same n_mcts traces at every step.
//
//   FixedRule rule(/*n_mcts=*/8);
//   PONDER_ASSIGN_OR_RETURN(StepPlan plan, rule.PlanStep(context, &search));
#ifndef PONDER_PLANNING_FIXED_RULE_H_
#define PONDER_PLANNING_FIXED_RULE_H_

#include "planning/planning_rule.h"
#include "planning/rule_registration.h"

namespace ponder {

class FixedRule final : public PlanningRule {
 public:
  static const RuleRegistration& Registration();

  explicit FixedRule(int n_mcts) : n_mcts_(n_mcts) {}
  absl::StatusOr<StepPlan> PlanStep(const StepContext& context,
                                    RootSearch* search) override;

 private:
  int n_mcts_;
};

}  // namespace ponder

#endif  // PONDER_PLANNING_FIXED_RULE_H_
