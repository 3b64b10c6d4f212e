add_library(ponder_common
  checksum.cc
  clock.cc
  exit_reason.cc
  file_limit.cc
  file_lock.cc
  file_util.cc
  interrupt.cc
  json.cc
  log.cc
  rate_limited_log.cc
  shortest_decimal.cc
)
# PUBLIC: common/json.h exposes nlohmann's types.
target_link_libraries(ponder_common PUBLIC
  ponder_base absl::status absl::statusor absl::strings absl::time
  nlohmann_json::nlohmann_json)
target_link_libraries(ponder_common PRIVATE PkgConfig::XXHASH)
