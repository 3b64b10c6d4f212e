# `ponder calibrate`: measures this build's costs with its real search,
# network and training code.
add_library(ponder_calibration calibration.cc)
target_link_libraries(ponder_calibration
  PUBLIC ponder_base ponder_common absl::statusor
  PRIVATE ponder_actor ponder_mcts ponder_learner ponder_net ponder_envs
  ponder_budget absl::status absl::strings absl::str_format)
