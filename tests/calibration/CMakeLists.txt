# `ponder calibrate`'s measurement, run for real on tiny batches.
ponder_test(calibration_test
  calibration_test.cc
  LIBS ponder_calibration ponder_budget ponder_envs ponder_common)
