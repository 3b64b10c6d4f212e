ponder_test(mcts_test
  mcts_test.cc
  LIBS ponder_mcts ponder_net ponder_testing_toy_mdp)
