add_library(ponder_planning
  gumbel_root.cc
  playout_cap.cc
)
# planning_budget.h includes mcts/mcts.h for ActionStats.
target_link_libraries(ponder_planning
  PUBLIC ponder_base ponder_mcts absl::status absl::statusor absl::span
  PRIVATE absl::strings)
