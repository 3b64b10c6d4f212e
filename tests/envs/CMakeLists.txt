# classic_parity_test and racecar_test compare with the reference
# trajectories in ../shared/reference/.
ponder_test(envs_test
  acrobot_test.cc
  classic_parity_test.cc
  env_bad_input_test.cc
  env_registry_test.cc
  env_restore_test.cc
  racecar_test.cc
  LIBS ponder_envs ponder_common ponder_testing_outside_loader
  READS_SHARED)
