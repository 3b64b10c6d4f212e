// The registry of planning rules: every rule this build has, in the order
// --planning's help and the settings table list them, and the rule a run's
// settings name, for the actor and the local agent to hand their episode
// player.
//
//   PONDER_ASSIGN_OR_RETURN(
//       std::unique_ptr<PlanningRule> rule,
//       MakePlanningRule(config.planning, config.n_mcts, num_actions));
//   for (const RuleRegistration* rule : PlanningRules()) ...  // names, options
//
// Adding a rule: its files, with its registration (rule_registration.h),
// and one line in planning_rules.cc's list.
#ifndef PONDER_PLANNING_PLANNING_RULES_H_
#define PONDER_PLANNING_PLANNING_RULES_H_

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "planning/planning_options.h"
#include "planning/planning_rule.h"
#include "planning/rule_registration.h"

namespace ponder {

// Every registered rule, in registration order.
const std::vector<const RuleRegistration*>& PlanningRules();
// The rule called `name`, or nullptr.
const RuleRegistration* FindPlanningRule(std::string_view name);
// The registered names, in registration order.
std::vector<std::string> PlanningRuleNames();

// The rule of `options` with a target mean (or, for fixed, exact count) of
// `n_mcts` traces per step in a task of `num_actions` actions.
// InvalidArgument for an unknown rule or settings out of range (naming the
// setting).
absl::StatusOr<std::unique_ptr<PlanningRule>> MakePlanningRule(
    const PlanningOptions& options, int n_mcts, int num_actions);

// What every rule's options require of each other (their ranges are the
// settings table's); the error names the flags.
absl::Status CheckRulesTogether(const PlanningOptions& options);

// The most traces one real step may run under `options` with a target mean
// of `n_mcts`: what a learner accepts from an actor.
int PlanningMaxTraces(const PlanningOptions& options, int n_mcts);

}  // namespace ponder

#endif  // PONDER_PLANNING_PLANNING_RULES_H_
