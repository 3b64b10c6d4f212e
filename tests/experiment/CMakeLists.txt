# The experiment library in-process; `ponder run`, `sweep` and `plot`
# through the real binary are in e2e/.
ponder_test(experiment_test
  child_process_test.cc
  paper_defaults_test.cc
  policy_entropy_test.cc
  progress_view_test.cc
  run_launcher_test.cc
  sweep_report_test.cc
  sweep_config_test.cc
  tuner_test.cc
  LIBS ponder_experiment ponder_paper_defaults ponder_net ponder_common)
