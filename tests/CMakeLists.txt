include(GoogleTest)

# ponder_test(NAME src... LIBS lib...): one GoogleTest executable, its tests
# registered with CTest. PONDER_SHARED_DIR tells tests where ../shared is;
# unique_tmpdir.cc gives each test process a TempDir() of its own.
set(PONDER_UNIQUE_TMPDIR_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/testing/unique_tmpdir.cc)
function(ponder_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS}
    ${PONDER_UNIQUE_TMPDIR_SOURCE})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    PONDER_SHARED_DIR="${PONDER_SHARED_DIR}"
    PONDER_BINARY="$<TARGET_FILE:ponder>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

ponder_test(toolchain_test toolchain/toolchain_test.cc
  LIBS ponder_proto cppzmq Eigen3::Eigen PkgConfig::BULLET absl::status absl::strings)

ponder_test(json_test common/json_test.cc LIBS ponder_common)
ponder_test(file_util_test common/file_util_test.cc LIBS ponder_common)

ponder_test(time_budget_test common/time_ledger_test.cc
  common/deadline_test.cc common/experiment_config_test.cc
  LIBS ponder_common)

ponder_test(cost_profile_test costs/cost_profile_test.cc
  LIBS ponder_costs ponder_mcts ponder_envs absl::strings)

ponder_test(classic_parity_test envs/classic_parity_test.cc LIBS ponder_envs)

ponder_test(net_test net/network_test.cc net/gradients_test.cc
  net/trainer_test.cc net/checkpoint_test.cc net/dense_test.cc
  LIBS ponder_net)
ponder_test(mcts_test mcts/mcts_test.cc LIBS ponder_mcts)
ponder_test(env_restore_test envs/env_restore_test.cc LIBS ponder_envs)
ponder_test(env_bad_input_test envs/env_bad_input_test.cc LIBS ponder_envs)
ponder_test(racecar_test envs/racecar_test.cc LIBS ponder_envs)
ponder_test(rollout_cli_test e2e/rollout_cli_test.cc LIBS ponder_envs)
add_dependencies(rollout_cli_test ponder)

# Deployment files (docker/, deploy/) checked offline against the real
# binary's flags. A missing docker-compose or kubectl fails them with a
# message naming the tool: CI machines have both, and a skip there would let
# a broken compose file or kustomization through unnoticed.
foreach(check compose manifests dockerfile)
  add_test(NAME deploy_${check}_test
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/deploy/${check}_test.py
      --source=${CMAKE_SOURCE_DIR} --ponder=$<TARGET_FILE:ponder>
      --build=${CMAKE_BINARY_DIR})
endforeach()
ponder_test(episode_player_test actor/episode_player_test.cc actor/episode_targets_test.cc
  LIBS ponder_actor)
ponder_test(training_pass_test learner/training_pass_test.cc
  learner/replay_composition_test.cc LIBS ponder_learner)
ponder_test(local_agent_test agent/local_agent_test.cc LIBS ponder_agent)

ponder_test(experiment_test experiment/child_process_test.cc
  experiment/policy_entropy_test.cc experiment/progress_view_test.cc
  experiment/run_launcher_test.cc experiment/sweep_report_test.cc
  experiment/sweep_spec_test.cc LIBS ponder_experiment)
# `ponder run`, `sweep` and `plot` end to end, through the real binary.
ponder_test(experiment_cli_test e2e/run_cli_test.cc
  e2e/sweep_cli_test.cc e2e/modeled_run_test.cc
  LIBS ponder_experiment)
add_dependencies(experiment_cli_test ponder)
# MountainCar must keep learning (a short deterministic modeled run).
ponder_test(mountaincar_learning_test e2e/mountaincar_learning_test.cc
  LIBS ponder_experiment absl::strings)
add_dependencies(mountaincar_learning_test ponder)

# The learner and two actors on separate network hosts (ip netns), compared
# with a loopback `ponder run`. Skips (77) when not root; CI runs as root.
add_test(NAME multihost_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/multihost_test.sh
    $<TARGET_FILE:ponder> ${CMAKE_SOURCE_DIR})
set_tests_properties(multihost_test PROPERTIES
  RUN_SERIAL TRUE SKIP_RETURN_CODE 77 TIMEOUT 400)

# The learner and actors as real processes over loopback sockets.
ponder_test(distributed_test e2e/distributed_test.cc
  LIBS ponder_experiment ponder_common ponder_proto cppzmq absl::strings
  absl::time)
add_dependencies(distributed_test ponder)

# Learner and actor as PID 1 of their own PID namespaces (as in a container)
# stop cleanly on SIGTERM. Skips (77) when not root.
add_test(NAME container_signal_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/container_signal_test.sh
    $<TARGET_FILE:ponder> ${CMAKE_SOURCE_DIR})
set_tests_properties(container_signal_test PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 200)
ponder_test(validation_test transport/validation_test.cc
  LIBS ponder_transport)
