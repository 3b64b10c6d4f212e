# The Python bridge on the pure-Python CartPole and on broken classes, all
# in this folder (PONDER_PYBRIDGE_TEST_DIR).
ponder_test(pybridge_test
  python_environment_test.cc
  python_errors_test.cc
  LIBS ponder_pybridge ponder_envs ponder_common absl::strings)
target_compile_definitions(pybridge_test PRIVATE
  PONDER_PYBRIDGE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
