# The run directory's library: records, CSV rows, the writer and the reader,
# and the Python scripts' copy of the column names.
ponder_test(rundir_test
  csv_rows_test.cc
  python_names_test.cc
  records_test.cc
  run_liveness_test.cc
  run_writer_test.cc
  LIBS ponder_rundir ponder_testing_python_names)
target_compile_definitions(rundir_test PRIVATE
  PONDER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
