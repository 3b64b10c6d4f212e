# Planning rules: how many traces each real step gets (planning_budget.h).
add_library(ponder_planning
  mcts_root_search.cc
)
target_link_libraries(ponder_planning
  PUBLIC ponder_base ponder_mcts absl::function_ref absl::status
  absl::statusor absl::span
  PRIVATE absl::strings)
