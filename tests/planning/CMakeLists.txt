ponder_test(planning_test
  gumbel_root_test.cc
  playout_cap_test.cc
  LIBS ponder_planning ponder_mcts ponder_net ponder_testing_toy_mdp)
