add_library(ponder_common
  checksum.cc
  clock.cc
  experiment_config.cc
  experiment_settings.cc
  file_util.cc
  interrupt.cc
  json.cc
  log.cc
  rate_limited_log.cc
  shortest_decimal.cc
)
# PUBLIC: common/json.h exposes nlohmann's types.
target_link_libraries(ponder_common PUBLIC
  ponder_base ponder_budget_kind ponder_planning_options absl::status
  absl::statusor absl::strings absl::time nlohmann_json::nlohmann_json)
# absl's flag syntax is the text of a setting (experiment_settings.cc); the
# flags themselves are defined in cli/.
target_link_libraries(ponder_common PRIVATE PkgConfig::XXHASH
  absl::flags_marshalling)
