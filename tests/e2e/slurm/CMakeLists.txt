# The Slurm tests (label slurm): sweeps and a distributed run submitted to a
# real Slurm cluster through the scripts `ponder sweep --emit=slurm` and
# `ponder run --emit=slurm` write. Not in the native stage (`ctest -LE
# "containers|slurm"`); `scripts/test.sh slurm` installs Slurm, starts a
# one-host cluster (cluster.sh) and runs them. Each skips (77), saying why,
# when no cluster answers.
foreach(test sweep resubmit run)
  add_test(NAME slurm_${test}_test
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_${test}_test.sh
      $<TARGET_FILE:ponder>)
  set_tests_properties(slurm_${test}_test PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 400 LABELS slurm)
endforeach()
