# The sweep directory: the names of its files and folders, its records
# (sweep.json, sweep.csv, results.md) with their writers and readers, and
# its locks; used by `ponder sweep`, `ponder plot` and the figures.
add_library(ponder_sweepdir
  sweep_directory.cc
  sweep_lock.cc
  sweep_records.cc
  sweep_config_file.cc
  sweep_tables.cc
  sweep_statistics.cc
  recommendation.cc
)
target_link_libraries(ponder_sweepdir PUBLIC ponder_base ponder_common
  ponder_rundir absl::status absl::statusor absl::strings absl::str_format)
