add_library(ponder_actor
  episode_targets.cc
  episode_environments.cc
  episode_player.cc
)
target_link_libraries(ponder_actor
  PUBLIC ponder_base ponder_mcts ponder_planning ponder_envs ponder_net
  ponder_common ponder_budget
  absl::function_ref absl::statusor
  PRIVATE absl::strings)

# The actor process (`ponder actor`).
add_library(ponder_actor_process actor_process.cc learner_link.cc)
# learner_link.h speaks the wire protocol over a transport Socket.
target_link_libraries(ponder_actor_process
  PUBLIC ponder_base ponder_common ponder_transport ponder_budget ponder_proto
  absl::function_ref absl::status
  PRIVATE ponder_actor ponder_mcts ponder_planning ponder_net absl::strings)
