# The global budget's meters, the time ledger and the cost profiles; the
# search counts the operations a modeled budget charges.
ponder_test(budget_test
  budget_kind_test.cc
  budget_meter_test.cc
  cost_profile_test.cc
  time_ledger_test.cc
  LIBS ponder_budget ponder_mcts ponder_envs ponder_net ponder_common
  ponder_proto ponder_testing_outside_loader absl::strings)
