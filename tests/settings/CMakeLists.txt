ponder_test(settings_test
  experiment_config_test.cc
  experiment_settings_test.cc
  LIBS ponder_settings absl::strings)
