add_library(ponder_actor
  episode_targets.cc
  episode_environments.cc
  episode_player.cc
  slot_player_factory.cc
)
target_link_libraries(ponder_actor
  PUBLIC ponder_base ponder_mcts ponder_planning ponder_envs ponder_net
  ponder_common ponder_budget
  absl::function_ref absl::statusor
  PRIVATE absl::strings)

# The actor process (`ponder actor`) and its session with the learner.
add_library(ponder_actor_process
  actor_process.cc
  actor_session.cc
  learner_link.cc
  player_resume_wire.cc
)
# learner_link.h speaks the wire protocol over a transport Socket;
# actor_session.h plays with ponder_actor's episode player;
# player_resume_wire.h carries the player's resume point in the protocol.
target_link_libraries(ponder_actor_process
  PUBLIC ponder_base ponder_common ponder_transport ponder_budget ponder_proto
  ponder_actor ponder_net
  absl::function_ref absl::status
  PRIVATE ponder_mcts ponder_planning absl::strings)
