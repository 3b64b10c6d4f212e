ponder_test(learner_test
  replay_composition_test.cc
  training_pass_test.cc
  LIBS ponder_learner ponder_net)
