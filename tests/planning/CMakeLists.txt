ponder_test(planning_test
  gumbel_rule_test.cc
  kl_rule_test.cc
  mcts_root_search_test.cc
  paper_rule_test.cc
  planning_rules_test.cc
  pcr_rule_test.cc
  visit_cap_rule_test.cc
  LIBS ponder_planning ponder_mcts ponder_net ponder_testing_toy_mdp)
