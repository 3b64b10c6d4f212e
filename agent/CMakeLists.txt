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
  PUBLIC ponder_actor ponder_base ponder_envs ponder_experiment ponder_net
  ponder_settings absl::statusor
  PRIVATE ponder_common ponder_rundir ponder_transport absl::status
  absl::strings absl::str_format)

# `ponder diagnose`: each step of an evaluation's episodes against a long
# reference search, and its files.
add_library(ponder_run_diagnosis
  diagnosis_files.cc
  run_diagnosis.cc
)
target_link_libraries(ponder_run_diagnosis
  PUBLIC ponder_run_evaluation absl::statusor
  PRIVATE ponder_actor ponder_common ponder_mcts ponder_transport
  absl::status absl::strings absl::str_format)
