ponder_test(settings_test
  experiment_config_test.cc
  experiment_settings_test.cc
  LIBS ponder_settings absl::strings)
# ResolveEnvFileHash hashes the example plugin.
add_dependencies(settings_test catch_plugin)
target_compile_definitions(settings_test PRIVATE
  PONDER_EXAMPLES_DIR="${CMAKE_BINARY_DIR}/examples")
