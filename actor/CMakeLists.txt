add_library(ponder_actor
  episode_targets.cc
  episode_environments.cc
  episode_player.cc
)
target_link_libraries(ponder_actor PUBLIC ponder_mcts ponder_proto cppzmq
  ponder_envs ponder_common absl::function_ref absl::status absl::statusor
  absl::strings)

# The actor process (`ponder actor`).
add_library(ponder_actor_process actor_process.cc learner_link.cc)
target_link_libraries(ponder_actor_process PUBLIC
  ponder_actor ponder_transport ponder_common absl::status absl::strings)
