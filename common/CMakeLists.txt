add_library(ponder_common
  clock.cc
)
target_link_libraries(ponder_common PUBLIC
  absl::status absl::statusor absl::strings absl::span)
