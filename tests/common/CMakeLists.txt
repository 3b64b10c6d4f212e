ponder_test(common_test
  deadline_test.cc
  experiment_config_test.cc
  file_util_test.cc
  json_test.cc
  time_ledger_test.cc
  LIBS ponder_common absl::strings)
