ponder_test(learner_test
  replay_composition_test.cc
  training_pass_test.cc
  LIBS ponder_learner ponder_net)
# The learner's session and its parts, driven over inproc:// sockets with a
# simulated clock.
ponder_test(learner_session_test
  actor_roster_test.cc
  claim_checks_test.cc
  learner_session_test.cc
  resume_point_test.cc
  run_statistics_test.cc
  LIBS ponder_learner_process ponder_rundir ponder_transport)
# The training schedule's saved state, for resuming runs.
ponder_test(training_state_test
  training_state_test.cc
  LIBS ponder_learner_process)
