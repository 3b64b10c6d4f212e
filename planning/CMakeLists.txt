# Planning rules: how many traces each real step gets (planning_rule.h), each
# registered once (rule_registration.h) in the registry (planning_rules.h).
add_library(ponder_planning
  fixed_rule.cc
  gumbel_rule.cc
  kl_rule.cc
  mcts_root_search.cc
  paper_rule.cc
  pcr_rule.cc
  planning_rules.cc
  rule_registration.cc
  visit_cap_rule.cc
)
# planning_rule.h includes mcts/mcts.h for ActionStats.
target_link_libraries(ponder_planning
  PUBLIC ponder_base ponder_common ponder_mcts absl::function_ref
  absl::status absl::statusor absl::span
  PRIVATE absl::strings)
