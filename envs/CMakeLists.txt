add_library(ponder_envs INTERFACE)
target_link_libraries(ponder_envs INTERFACE ponder_common absl::status absl::statusor absl::span)
