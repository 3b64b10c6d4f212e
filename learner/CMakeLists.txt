add_library(ponder_learner
  replay_buffer.cc
  replay_composition.cc
  training_pass.cc
)
target_link_libraries(ponder_learner
  PUBLIC ponder_base ponder_net ponder_common ponder_budget absl::statusor absl::span
  PRIVATE absl::strings)

# The learner process (`ponder learner`): its session with the actors, the
# training schedule and the records it leaves in the run directory. Its
# headers take a transport Socket, a RunWriter and the network.
add_library(ponder_learner_process
  actor_admission.cc
  actor_outbox.cc
  actor_roster.cc
  claim_checks.cc
  episode_assembler.cc
  learner_messages.cc
  learner_process.cc
  learner_session.cc
  learner_training.cc
  resume_point.cc
  run_checkpoints.cc
  run_finishing.cc
  run_report.cc
  run_statistics.cc
  sample_intake.cc
  training_schedule.cc
  training_state_file.cc
)
target_link_libraries(ponder_learner_process
  PUBLIC ponder_base ponder_learner ponder_common ponder_rundir
  ponder_metrics ponder_transport ponder_budget ponder_net ponder_proto absl::function_ref
  absl::status absl::statusor
  PRIVATE absl::strings absl::str_format)
