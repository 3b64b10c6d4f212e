# Every setting of one experiment (experiment_config.h) and their one table
# (experiment_settings.h). Above envs/ and planning/: the table's help and
# syntax name their registries' environments and rules, and the planning
# rules' registrations give their options' rows.
add_library(ponder_settings
  experiment_config.cc
  experiment_settings.cc
)
target_link_libraries(ponder_settings
  PUBLIC ponder_base ponder_common ponder_planning absl::status
  absl::statusor absl::strings
  PRIVATE ponder_envs absl::time absl::flags_marshalling)
