# Google Benchmark executables: `build/bench/<name>`.
function(ponder_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ponder_base benchmark::benchmark)
endfunction()

ponder_benchmark(env_bench env_bench.cc)
target_link_libraries(env_bench PRIVATE ponder_envs ponder_pybridge)
# The example plugins and the pure-Python CartPole, beside the built-ins.
add_dependencies(env_bench catch_plugin cartpole_plugin)
target_compile_definitions(env_bench PRIVATE
  PONDER_EXAMPLES_DIR="${CMAKE_BINARY_DIR}/examples"
  PONDER_PYBRIDGE_TEST_DIR="${CMAKE_SOURCE_DIR}/tests/pybridge")

ponder_benchmark(net_bench net_bench.cc)
target_link_libraries(net_bench PRIVATE ponder_net ponder_common)

ponder_benchmark(search_bench search_bench.cc)
target_link_libraries(search_bench PRIVATE ponder_agent ponder_actor ponder_mcts
  ponder_budget ponder_envs ponder_net ponder_common ponder_paper_defaults)

# Not a benchmark: the racecar's errors against the PyBullet reference for a
# trial calibration (see racecar_fit.cc).
add_executable(racecar_fit racecar_fit.cc)
target_link_libraries(racecar_fit PRIVATE ponder_base ponder_envs)
target_compile_definitions(racecar_fit PRIVATE
  PONDER_SHARED_DIR="${PONDER_SHARED_DIR}")

ponder_benchmark(transport_bench transport_bench.cc)
target_link_libraries(transport_bench PRIVATE ponder_transport ponder_learner
  ponder_net ponder_common)
