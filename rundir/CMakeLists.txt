# The run directory: the names of its files and its records, written by the
# learner and read by `ponder run`, `ponder sweep` and the figures.
add_library(ponder_rundir
  csv_rows.cc
  records.cc
  run_directory.cc
  run_reader.cc
  run_lock.cc
  run_writer.cc
)
target_link_libraries(ponder_rundir PUBLIC ponder_base ponder_common
  ponder_settings ponder_budget ponder_proto
  absl::status absl::statusor absl::strings absl::str_format absl::time)
