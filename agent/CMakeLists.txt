add_library(ponder_agent
  local_agent.cc
)
target_link_libraries(ponder_agent
  PUBLIC ponder_base ponder_learner ponder_mcts ponder_net ponder_common
  ponder_settings
  absl::statusor
  PRIVATE ponder_actor ponder_envs ponder_paper_defaults ponder_planning
  absl::strings)
