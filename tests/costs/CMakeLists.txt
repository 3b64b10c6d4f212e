ponder_test(costs_test
  cost_profile_test.cc
  LIBS ponder_costs ponder_mcts ponder_envs ponder_net ponder_common
  absl::strings)
