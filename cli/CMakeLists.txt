# The `ponder` binary: one executable, one subcommand per job.
add_executable(ponder main.cc
  actor_command.cc
  calibrate_command.cc
  check_env_command.cc
  compare_command.cc
  connect_flag.cc
  diagnose_command.cc
  emit_flag.cc
  eval_command.cc
  experiment_flags.cc
  key_flags.cc
  keygen_command.cc
  learner_command.cc
  out_flag.cc
  own_flags.cc
  resume_flag.cc
  slurm_flags.cc
  probe_command.cc
  env_flags.cc
  flag_values.cc
  plot_command.cc
  run_command.cc
  run_keys.cc
  serve_command.cc
  sweep_command.cc
  tune_command.cc
  rollout_command.cc
  watch_flags.cc
)
target_link_libraries(ponder PRIVATE ponder_base
  ponder_common ponder_envs ponder_pybridge ponder_mcts ponder_budget ponder_calibration
  ponder_proto ponder_transport ponder_actor_process ponder_learner_process
  ponder_experiment ponder_paper_defaults ponder_run_evaluation
  ponder_run_diagnosis ponder_metrics
  ponder_serve
  absl::status absl::statusor absl::strings absl::str_format absl::time
  absl::flags absl::flags_commandlineflag absl::flags_marshalling
  absl::flags_parse
  absl::flags_reflection absl::flags_usage)
