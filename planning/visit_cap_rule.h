// `--planning=visit_cap`: count what the re-rooted tree already holds.
//
// A step runs max(min, n_mcts - reused) new traces, where reused are the
// root's visits kept from the previous step, so the root holds about n_mcts
// visits at every step instead of n_mcts new ones on top of the kept ones.
// min is --visit_cap_min.
//
//   VisitCapRule rule(/*n_mcts=*/16, /*min=*/1);
//   PONDER_ASSIGN_OR_RETURN(StepPlan plan, rule.PlanStep(context, &search));
#ifndef PONDER_PLANNING_VISIT_CAP_RULE_H_
#define PONDER_PLANNING_VISIT_CAP_RULE_H_

#include "planning/planning_rule.h"
#include "planning/rule_registration.h"

namespace ponder {

class VisitCapRule final : public PlanningRule {
 public:
  static const RuleRegistration& Registration();

  VisitCapRule(int n_mcts, int min) : n_mcts_(n_mcts), min_(min) {}

  absl::StatusOr<StepPlan> PlanStep(const StepContext& context,
                                    RootSearch* search) override;

 private:
  int n_mcts_;
  int min_;
};

}  // namespace ponder

#endif  // PONDER_PLANNING_VISIT_CAP_RULE_H_
