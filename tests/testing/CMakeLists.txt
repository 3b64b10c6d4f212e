# Helpers shared by several suites.

# unique_tmpdir.cc, in every test executable (see ponder_test). An OBJECT
# library, so that its static initialiser is linked although nothing
# refers to it.
add_library(ponder_testing_tmpdir OBJECT unique_tmpdir.cc)
target_link_libraries(ponder_testing_tmpdir PRIVATE ponder_base)

# Header-only helpers, with what their headers include.
add_library(ponder_testing_toy_mdp INTERFACE)  # toy_mdp.h
target_link_libraries(ponder_testing_toy_mdp INTERFACE
  ponder_envs absl::status absl::statusor absl::strings)
add_library(ponder_testing_ponder_process INTERFACE)  # ponder_process.h
target_link_libraries(ponder_testing_ponder_process INTERFACE
  ponder_experiment ponder_common GTest::gtest)
add_library(ponder_testing_outside_loader INTERFACE)  # outside_loader.h
target_link_libraries(ponder_testing_outside_loader INTERFACE ponder_envs)
add_library(ponder_testing_sanitizers INTERFACE)  # sanitizers.h
add_library(ponder_testing_python_names INTERFACE)  # python_names.h
add_library(ponder_testing_run_checks INTERFACE)  # run_checks.h
target_link_libraries(ponder_testing_run_checks INTERFACE
  ponder_rundir GTest::gtest)
add_library(ponder_testing_processes INTERFACE)  # processes.h
target_link_libraries(ponder_testing_processes INTERFACE
  ponder_experiment ponder_rundir ponder_common absl::strings absl::time)

# netns_harness.sh is sourced by e2e/'s scripts that run ponder in network
# namespaces.

# Valid messages of every kind, and seeded mutations of them: the seeds of
# fuzz/'s corpus and the hostile peers of e2e/wire_flood_test.cc.
add_library(ponder_testing_envelopes
  envelope_mutator.cc
  valid_envelopes.cc
)
target_link_libraries(ponder_testing_envelopes
  PUBLIC ponder_base ponder_common ponder_proto absl::statusor
  PRIVATE ponder_envs ponder_budget ponder_net ponder_transport
  ponder_learner_process absl::strings)
