# End to end: the real `ponder` binary, several processes, real sockets.
# One executable per suite, named after its file.

# `ponder rollout` as a user runs it.
ponder_test(rollout_cli_test rollout_cli_test.cc
  LIBS ponder_envs ponder_common absl::strings
  RUNS_PONDER)

# `ponder run`, `sweep` and `plot`.
ponder_test(run_cli_test run_cli_test.cc
  LIBS ponder_experiment ponder_common ponder_testing_ponder_process
  RUNS_PONDER)
# `ponder run` and `sweep` when their parts are killed.
ponder_test(run_crash_test run_crash_test.cc
  LIBS ponder_experiment ponder_common ponder_testing_ponder_process
  ponder_testing_processes absl::strings absl::time
  ponder_testing_run_checks
  RUNS_PONDER)
ponder_test(sweep_crash_test sweep_crash_test.cc
  LIBS ponder_experiment ponder_common ponder_testing_ponder_process
  ponder_testing_processes absl::strings absl::time
  RUNS_PONDER)
ponder_test(sweep_cli_test sweep_cli_test.cc
  LIBS ponder_experiment ponder_common ponder_testing_ponder_process
  absl::strings
  RUNS_PONDER)
# `ponder compare` of several sweep directories.
ponder_test(compare_cli_test compare_cli_test.cc
  LIBS ponder_rundir ponder_sweepdir ponder_common
  ponder_testing_ponder_process absl::strings
  RUNS_PONDER)
ponder_test(tune_cli_test tune_cli_test.cc
  LIBS ponder_experiment ponder_common ponder_testing_ponder_process
  absl::strings
  RUNS_PONDER)
# One learner per run directory, links never followed, a resume bound to
# its run, a finished run without its final checkpoint.
ponder_test(run_files_test run_files_test.cc
  LIBS ponder_experiment ponder_common ponder_testing_ponder_process
  ponder_testing_processes absl::strings absl::time
  ponder_testing_run_checks
  RUNS_PONDER)
# A full disk on a small tmpfs (skipped without root).
ponder_test(full_disk_test full_disk_test.cc
  LIBS ponder_experiment ponder_common ponder_testing_ponder_process
  ponder_testing_processes absl::strings absl::time
  ponder_testing_run_checks
  RUNS_PONDER)
# A modeled budget makes a run the same under any load.
ponder_test(modeled_run_test modeled_run_test.cc
  LIBS ponder_experiment ponder_common ponder_testing_ponder_process
  absl::strings
  RUNS_PONDER)
# `ponder eval` on a real short run: eval.csv, determinism, the raw
# policy, bad input.
ponder_test(eval_cli_test eval_cli_test.cc
  LIBS ponder_rundir ponder_common ponder_testing_ponder_process
  absl::strings
  RUNS_PONDER)
# `ponder diagnose` on real short runs: a row per step eval plays, bounded
# measures, argmax actions, the same bytes, bad input.
ponder_test(diagnose_cli_test diagnose_cli_test.cc
  LIBS ponder_common ponder_testing_ponder_process absl::strings
  RUNS_PONDER)
# MountainCar must keep learning (a short deterministic modeled run).
ponder_test(mountaincar_learning_test mountaincar_learning_test.cc
  LIBS ponder_common ponder_testing_ponder_process absl::strings
  RUNS_PONDER)

# Environments from C plugins: check-env, the documented build line, run,
# sweep and the refusal of an actor with another build (the test plugins
# are built in tests/envs/).
ponder_test(plugin_cli_test plugin_cli_test.cc
  LIBS ponder_experiment ponder_common ponder_testing_ponder_process
  absl::strings
  RUNS_PONDER)
add_dependencies(plugin_cli_test ponder_test_plugins)
target_compile_definitions(plugin_cli_test PRIVATE
  PONDER_TEST_PLUGIN_DIR="${PONDER_TEST_PLUGIN_DIR}"
  PONDER_EXAMPLES_DIR="${CMAKE_BINARY_DIR}/examples"
  PONDER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The learner and actors as real processes over loopback sockets
# (cluster.h starts them).
ponder_test(distributed_test distributed_test.cc
  LIBS ponder_experiment ponder_common ponder_proto cppzmq absl::strings
  absl::time
  RUNS_PONDER)

# Crashes: kill -9 of learners and actors, replacements, resumed runs.
ponder_test(crash_test crash_test.cc
  LIBS ponder_experiment ponder_common absl::strings absl::time
  RUNS_PONDER)

# The checks of meaning on real episodes, and episodes sent in parts.
ponder_test(episode_meaning_test episode_meaning_test.cc
  LIBS ponder_actor_process ponder_experiment ponder_common ponder_proto
  cppzmq absl::strings
  RUNS_PONDER)

# CURVE keys: keygen, a keyed run that refuses peers without the right
# keys, an exposed bind refused without keys, bad key files.
ponder_test(curve_auth_test curve_auth_test.cc
  LIBS ponder_experiment ponder_common ponder_testing_ponder_process
  absl::strings absl::str_format
  RUNS_PONDER)

# The learner and two actors on separate network hosts (ip netns), compared
# with a loopback `ponder run`. Skips (77) when not root; CI runs as root.
add_test(NAME multihost_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multihost_test.sh
    $<TARGET_FILE:ponder> ${CMAKE_SOURCE_DIR})
set_tests_properties(multihost_test PROPERTIES
  RUN_SERIAL TRUE SKIP_RETURN_CODE 77 TIMEOUT 400 LABELS e2e)

# Learner and actor as PID 1 of their own PID namespaces (as in a container)
# stop cleanly on SIGTERM. Skips (77) when not root.
add_test(NAME container_signal_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/container_signal_test.sh
    $<TARGET_FILE:ponder> ${CMAKE_SOURCE_DIR})
set_tests_properties(container_signal_test PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 200 LABELS e2e)

# A learner flooded with 10^6 mutated messages from hostile peers while a
# real actor plays (about 1.5 min; under ASan a fifth of the flood).
ponder_test(wire_flood_test wire_flood_test.cc
  LIBS ponder_testing_envelopes ponder_transport ponder_experiment
  ponder_common ponder_proto cppzmq absl::strings
  RUNS_PONDER)

# Attacks on the learner (strangers that are never admitted, an admitted
# impostor that lies), each compared with the same run without the attack.
ponder_test(attack_test attack_test.cc
  LIBS ponder_transport ponder_rundir ponder_experiment ponder_budget
  ponder_common
  ponder_proto cppzmq absl::strings absl::time
  RUNS_PONDER)

# Floods that grew the learner's log or killed it (strings that are not
# UTF-8, old-protocol Hellos, an actor that never reads, 1,100 idle TCP
# connections under a 1,024 open-file limit), each measured.
ponder_test(flood_test flood_test.cc
  LIBS ponder_transport ponder_rundir ponder_experiment ponder_common
  ponder_proto cppzmq
  absl::strings absl::time
  RUNS_PONDER)

# The image and the compose cluster on a real Docker engine (label
# containers, not e2e: they need root and the engine).
add_subdirectory(containers)

# Python environments (tests/pybridge/'s classes) through the real binary.
ponder_test(python_env_test python_env_test.cc
  LIBS ponder_rundir ponder_common ponder_testing_ponder_process
  absl::strings
  RUNS_PONDER)
target_compile_definitions(python_env_test PRIVATE
  PONDER_PYBRIDGE_TEST_DIR="${CMAKE_SOURCE_DIR}/tests/pybridge")

# Sweeps and a distributed run on a real Slurm cluster (label slurm, not
# e2e: they need the cluster scripts/test.sh slurm starts).
add_subdirectory(slurm)
