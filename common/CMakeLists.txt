add_library(ponder_common
  clock.cc
  file_util.cc
  json.cc
)
target_link_libraries(ponder_common PUBLIC
  absl::status absl::statusor absl::strings absl::span)
