# One folder per module, one GoogleTest executable per folder, named after
# it (tests/net/ builds net_test); shared helpers in testing/; suites that
# start the real `ponder` binary or several processes in e2e/, one
# executable per suite; checks of the deployment files in deploy/, of the
# includes against the layer order in architecture/. Every
# test is labelled with its folder: `ctest -L e2e`, `ctest -LE e2e`.
include(GoogleTest)

# ponder_test(NAME src... LIBS lib... [RUNS_PONDER] [READS_SHARED]): one
# GoogleTest executable, its tests registered with CTest and labelled with
# the folder it is defined in. Every executable links testing/'s
# unique_tmpdir.cc, which gives each test process a TempDir() of its own.
# RUNS_PONDER: the tests start the real binary, whose path PONDER_BINARY
# names (and which is built first). READS_SHARED: PONDER_SHARED_DIR names
# ../shared, where the reference trajectories are.
function(ponder_test name)
  cmake_parse_arguments(ARG "RUNS_PONDER;READS_SHARED" "" "LIBS"
                        ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ponder_base ${ARG_LIBS}
                        ponder_testing_tmpdir GTest::gtest_main GTest::gmock)
  if(ARG_RUNS_PONDER)
    target_compile_definitions(${name} PRIVATE
      PONDER_BINARY="$<TARGET_FILE:ponder>")
    add_dependencies(${name} ponder)
  endif()
  if(ARG_READS_SHARED)
    target_compile_definitions(${name} PRIVATE
      PONDER_SHARED_DIR="${PONDER_SHARED_DIR}")
  endif()
  get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${folder})
endfunction()

add_subdirectory(testing)

add_subdirectory(toolchain)
add_subdirectory(common)
add_subdirectory(envs)
add_subdirectory(pybridge)
add_subdirectory(budget)
add_subdirectory(net)
add_subdirectory(mcts)
add_subdirectory(planning)
add_subdirectory(settings)
add_subdirectory(transport)
add_subdirectory(rundir)
add_subdirectory(sweepdir)
add_subdirectory(metrics)
add_subdirectory(actor)
add_subdirectory(learner)
add_subdirectory(agent)
add_subdirectory(experiment)
add_subdirectory(calibration)
add_subdirectory(serve)

add_subdirectory(architecture)
add_subdirectory(deploy)
add_subdirectory(e2e)
