# classic_parity_test and racecar_test compare with the reference
# trajectories in ../shared/reference/.
ponder_test(envs_test
  acrobot_test.cc
  classic_parity_test.cc
  env_bad_input_test.cc
  env_check_test.cc
  env_registry_test.cc
  env_restore_test.cc
  plugin_environment_test.cc
  plugin_loader_test.cc
  racecar_test.cc
  LIBS ponder_envs ponder_common ponder_testing_outside_loader absl::str_format
  READS_SHARED)

# Plugins for the loader's and check-env's tests, built with the examples'
# ponder_plugin() (examples/CMakeLists.txt) into this folder: faulty_*.so
# (plugins/faulty.c, one fault each), broken_catch_*.so (plugins/
# broken_catch.c: a faulty restore, observation or reset of the example) and
# catch_variant.so (the example built with another constant, for the
# refusal of an actor with another build, tests/e2e/plugin_cli_test.cc).
set(faulty_plugins ok create observation_size reward_range reset step reward
  terminated nan save_size abi_version no_step no_entry)
set(test_plugins)
foreach(fault IN LISTS faulty_plugins)
  string(TOUPPER "FAULT_${fault}" define)
  ponder_plugin(faulty_${fault}_plugin faulty_${fault} plugins/faulty.c
    DEFINES ${define})
  list(APPEND test_plugins faulty_${fault}_plugin)
endforeach()
foreach(fault restore observe reset)
  string(TOUPPER "BROKEN_${fault}" define)
  ponder_plugin(broken_catch_${fault}_plugin broken_catch_${fault}
    plugins/broken_catch.c DEFINES ${define})
  target_include_directories(broken_catch_${fault}_plugin PRIVATE
    ${CMAKE_SOURCE_DIR}/examples)
  list(APPEND test_plugins broken_catch_${fault}_plugin)
endforeach()
ponder_plugin(catch_variant_plugin catch_variant
  ${CMAKE_SOURCE_DIR}/examples/catch/catch.c DEFINES CATCH_PADDLE_START=0)
list(APPEND test_plugins catch_variant_plugin)
add_custom_target(ponder_test_plugins)
add_dependencies(ponder_test_plugins ${test_plugins} catch_plugin
  cartpole_plugin)
set(PONDER_TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)

add_dependencies(envs_test ponder_test_plugins)
target_compile_definitions(envs_test PRIVATE
  PONDER_TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  PONDER_EXAMPLES_DIR="${CMAKE_BINARY_DIR}/examples")
