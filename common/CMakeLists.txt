add_library(ponder_common
  clock.cc
  deadline.cc
  experiment_config.cc
  file_util.cc
  json.cc
  operation_counts.cc
  shortest_decimal.cc
  time_ledger.cc
)
# PUBLIC: common/json.h exposes nlohmann's types.
target_link_libraries(ponder_common PUBLIC
  absl::status absl::statusor absl::strings absl::span
  nlohmann_json::nlohmann_json)
