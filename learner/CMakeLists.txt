add_library(ponder_learner
  replay_buffer.cc
  replay_composition.cc
  training_pass.cc
)
target_link_libraries(ponder_learner
  PUBLIC ponder_base ponder_net ponder_common absl::statusor absl::span
  PRIVATE absl::strings)

# The learner process (`ponder learner`) and the run directory it writes.
add_library(ponder_learner_process learner_process.cc run_recorder.cc)
target_link_libraries(ponder_learner_process
  PUBLIC ponder_base ponder_learner ponder_common absl::function_ref
  absl::status absl::statusor
  PRIVATE ponder_transport ponder_costs ponder_net absl::strings
  absl::str_format)
