# The sweep directory's library: names, locks, sweep.json, the tables, and
# the Python scripts' copy of the names.
ponder_test(sweepdir_test
  python_names_test.cc
  sweep_lock_test.cc
  sweep_config_file_test.cc
  sweep_tables_test.cc
  sweep_statistics_test.cc
  recommendation_test.cc
  LIBS ponder_sweepdir ponder_testing_python_names)
target_compile_definitions(sweepdir_test PRIVATE
  PONDER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
