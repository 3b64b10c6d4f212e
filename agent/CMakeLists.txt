add_library(ponder_agent
  local_agent.cc
)
target_link_libraries(ponder_agent PUBLIC ponder_actor ponder_learner
  ponder_envs ponder_mcts ponder_net ponder_common absl::status
  absl::statusor absl::strings)
