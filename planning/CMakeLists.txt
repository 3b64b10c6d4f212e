# Planning rules: how many traces each real step gets (planning_budget.h).

# The options alone, for common/experiment_config.h (which holds them)
# without the search.
add_library(ponder_planning_options planning_options.cc)
target_link_libraries(ponder_planning_options
  PUBLIC ponder_base absl::status absl::strings)

add_library(ponder_planning
  gumbel_root.cc
  kl_rule.cc
  mcts_root_search.cc
  paper_rule.cc
  planning_rules.cc
  playout_cap.cc
  visit_cap_rule.cc
)
# planning_budget.h includes mcts/mcts.h for ActionStats.
target_link_libraries(ponder_planning
  PUBLIC ponder_base ponder_mcts ponder_planning_options absl::function_ref
  absl::status absl::statusor absl::span
  PRIVATE absl::strings)
