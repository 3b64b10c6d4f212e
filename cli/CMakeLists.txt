# The `ponder` binary: one executable, one subcommand per job.
add_executable(ponder main.cc)
target_link_libraries(ponder PRIVATE ponder_common absl::flags absl::flags_parse absl::strings)
