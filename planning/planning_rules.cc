#include "planning/planning_rules.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/status_macros.h"
#include "planning/fixed_rule.h"
#include "planning/gumbel_rule.h"
#include "planning/kl_rule.h"
#include "planning/paper_rule.h"
#include "planning/pcr_rule.h"
#include "planning/visit_cap_rule.h"

namespace ponder {

const std::vector<const RuleRegistration*>& PlanningRules() {
  static const auto* const rules = new std::vector<const RuleRegistration*>{
      &FixedRule::Registration(),    &PaperRule::Registration(),
      &VisitCapRule::Registration(), &KlRule::Registration(),
      &PcrRule::Registration(),      &GumbelRule::Registration(),
  };
  return *rules;
}

const RuleRegistration* FindPlanningRule(std::string_view name) {
  for (const RuleRegistration* rule : PlanningRules()) {
    if (rule->name == name) return rule;
  }
  return nullptr;
}

std::vector<std::string> PlanningRuleNames() {
  std::vector<std::string> names;
  for (const RuleRegistration* rule : PlanningRules()) {
    names.push_back(rule->name);
  }
  return names;
}

absl::StatusOr<std::unique_ptr<PlanningRule>> MakePlanningRule(
    const PlanningOptions& options, int n_mcts, int num_actions) {
  if (n_mcts < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("--n_mcts must be >= 1 (got '", n_mcts, "')"));
  }
  if (num_actions < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("planning: a task of ", num_actions, " actions"));
  }
  const RuleRegistration* rule = FindPlanningRule(options.rule);
  if (rule == nullptr) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--planning must be one of ", absl::StrJoin(PlanningRuleNames(), ", "),
        " (got '", options.rule, "')"));
  }
  PONDER_RETURN_IF_ERROR(CheckRuleOptions(*rule, options));
  return rule->make(options, n_mcts);
}

absl::Status CheckRulesTogether(const PlanningOptions& options) {
  for (const RuleRegistration* rule : PlanningRules()) {
    if (rule->check_together) {
      PONDER_RETURN_IF_ERROR(rule->check_together(options));
    }
  }
  return absl::OkStatus();
}

int PlanningMaxTraces(const PlanningOptions& options, int n_mcts) {
  const RuleRegistration* rule = FindPlanningRule(options.rule);
  if (rule == nullptr || !rule->max_traces) return n_mcts;
  return rule->max_traces(options, n_mcts);
}

}  // namespace ponder
