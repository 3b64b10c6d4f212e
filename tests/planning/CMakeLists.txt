ponder_test(planning_test
  mcts_root_search_test.cc
  LIBS ponder_planning ponder_mcts ponder_net ponder_testing_toy_mdp)
