add_library(ponder_learner
  replay_buffer.cc
  replay_composition.cc
  training_pass.cc
)
target_link_libraries(ponder_learner PUBLIC ponder_net ponder_proto cppzmq
  ponder_common absl::status absl::statusor absl::strings absl::span)

# The learner process (`ponder learner`): its session with the actors, the
# training schedule and the records it leaves in the run directory.
add_library(ponder_learner_process
  actor_roster.cc
  learner_process.cc
  learner_session.cc
  run_report.cc
  run_statistics.cc
  training_schedule.cc
)
target_link_libraries(ponder_learner_process PUBLIC
  ponder_learner ponder_transport ponder_rundir ponder_common absl::status
  absl::strings absl::str_format)
