add_library(ponder_common
  clock.cc
  deadline.cc
  experiment_config.cc
  file_util.cc
  json.cc
  operation_counts.cc
  time_ledger.cc
)
target_link_libraries(ponder_common PUBLIC
  ponder_base absl::status absl::statusor absl::strings)
