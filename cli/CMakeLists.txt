# The `ponder` binary: one executable, one subcommand per job.
add_executable(ponder main.cc
  env_flags.cc
  rollout_command.cc
)
target_link_libraries(ponder PRIVATE ponder_common ponder_envs absl::flags absl::flags_parse absl::strings)
