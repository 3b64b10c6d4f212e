add_library(ponder_agent
  local_agent.cc
)
target_link_libraries(ponder_agent
  PUBLIC ponder_base ponder_learner ponder_mcts ponder_net ponder_common
  ponder_settings
  absl::statusor
  PRIVATE ponder_actor ponder_envs ponder_paper_defaults ponder_planning
  absl::strings)

# `ponder eval`: an ended run's network played again, and its files.
add_library(ponder_run_evaluation
  evaluation_files.cc
  run_evaluation.cc
)
target_link_libraries(ponder_run_evaluation
  PUBLIC ponder_base ponder_envs ponder_experiment absl::statusor
  PRIVATE ponder_actor ponder_common ponder_net ponder_rundir
  ponder_settings ponder_transport absl::status absl::strings
  absl::str_format)
