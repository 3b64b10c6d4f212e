add_library(ponder_mcts
  exploration.cc
  mcts.cc
)
target_link_libraries(ponder_mcts PUBLIC ponder_envs ponder_net
  absl::function_ref absl::status absl::statusor absl::strings absl::span)
