add_library(ponder_mcts
  exploration.cc
  mcts.cc
)
# mcts.h includes the Environment (envs/) and Evaluator (net/) interfaces.
target_link_libraries(ponder_mcts
  PUBLIC ponder_base ponder_common ponder_budget ponder_envs ponder_net
  absl::function_ref
  absl::status absl::statusor absl::span
  PRIVATE absl::strings)
