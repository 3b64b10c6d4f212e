cmake_minimum_required(VERSION 3.25)
# C for the environment plugins of examples/ (include/ponder_env_plugin.h).
project(ponder VERSION 0.1.0 LANGUAGES C CXX)

# Release with optimisation unless the user asks otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ponder_base asks for C++20; no GNU extensions (-std=c++20, not gnu++20).
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Portable by default (images ship this build). Local builds may opt in to the
# host's instruction set; every target gets the same flags (through
# ponder_base) because Eigen's fixed-size alignment depends on them.
option(PONDER_NATIVE "Compile for the host CPU (-march=native)" OFF)
# Or for a named CPU level, as the image's variants are (docker/Dockerfile's
# PONDER_CPU, e.g. x86-64-v3): such a build runs only on CPUs that have it.
set(PONDER_MARCH "" CACHE STRING
    "Compile for this CPU (-march=PONDER_MARCH); empty: portable")
if(PONDER_NATIVE AND PONDER_MARCH)
  message(FATAL_ERROR "PONDER_NATIVE and PONDER_MARCH=${PONDER_MARCH} "
    "both choose the CPU; set one")
elseif(PONDER_NATIVE)
  set(PONDER_MARCH_FLAG "-march=native")
elseif(PONDER_MARCH)
  set(PONDER_MARCH_FLAG "-march=${PONDER_MARCH}")
endif()
# OFF builds the libraries and the `ponder` binary only, without looking for
# GoogleTest or Google Benchmark (the Docker image builds so).
option(PONDER_BUILD_TESTS "Build the tests and benchmarks" ON)
# The benchmarks (bench/) with the tests; the sanitizer stage builds none.
option(PONDER_BUILD_BENCHMARKS "Build the benchmarks too (with PONDER_BUILD_TESTS)" ON)
# A tree for finding memory errors and undefined behaviour (build-asan/ in
# scripts/test.sh): every Ponder target built with ASan and UBSan, and UBSan
# errors fatal so that a test fails on them.
option(PONDER_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
# The libFuzzer targets in fuzz/ (clang only; implies PONDER_SANITIZE and
# instruments every target for libFuzzer's coverage). Build them alone:
# `cmake --build build-fuzz --target ponder_fuzzers` (fuzz/CMakeLists.txt).
option(PONDER_FUZZ "Build the libFuzzer targets (clang)" OFF)
# `ponder serve`'s page, with the chart library scripts/setup.sh installs
# from npm (serve/CMakeLists.txt); OFF serves its JSON only (the Docker image
# builds so).
option(PONDER_SERVE_PAGE "Build ponder serve's page (uPlot from scripts/setup.sh)" ON)

find_package(PkgConfig REQUIRED)
find_package(cppzmq CONFIG REQUIRED)
find_package(Protobuf REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(absl CONFIG REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json 3 CONFIG REQUIRED)
if(PONDER_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
  find_package(benchmark REQUIRED)
  # Where the reference trajectories live; tests read them from here.
  set(PONDER_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared"
      CACHE PATH "Folder holding spec/ and reference/")
endif()

# What every Ponder target builds with; each library links it PUBLIC, so
# whatever includes a Ponder header gets it too. Sources include each other
# from the top folder ("net/network.h"), generated files from the build
# folder ("proto/ponder.pb.h", "common/build_info.h").
add_library(ponder_base INTERFACE)
target_include_directories(ponder_base INTERFACE
  ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
target_compile_features(ponder_base INTERFACE cxx_std_20)
# Never -ffast-math: the classic-control environments must match gym bit for bit.
target_compile_options(ponder_base INTERFACE
  -Wall -Wextra -Wno-unused-parameter ${PONDER_MARCH_FLAG})
if(PONDER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT PONDER_BUILD_TESTS)
    message(FATAL_ERROR "PONDER_FUZZ needs clang "
      "(-DCMAKE_CXX_COMPILER=clang++-14) and PONDER_BUILD_TESTS")
  endif()
  set(PONDER_SANITIZE ON)
  target_compile_options(ponder_base INTERFACE -fsanitize=fuzzer-no-link)
endif()
if(PONDER_SANITIZE)
  target_compile_options(ponder_base INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer
    -fsanitize-ignorelist=${CMAKE_SOURCE_DIR}/tests/sanitizer_ignorelist.txt)
  target_link_options(ponder_base INTERFACE -fsanitize=address,undefined)
  # Eigen's matrix products take their packing buffers (hundreds of KB for
  # the paper's network) from the heap above 128 KB; ASan maps every such
  # block afresh, and the page faults made each product several times
  # slower. On the stack they cost nothing, and ASan still guards them.
  target_compile_definitions(ponder_base INTERFACE
    EIGEN_STACK_ALLOCATION_LIMIT=1048576)
endif()

# Build provenance for config.json (common/build_info.h).
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE PONDER_GIT_REVISION
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT PONDER_GIT_REVISION)
  set(PONDER_GIT_REVISION "unknown")
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" PONDER_BUILD_TYPE_UPPER)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${PONDER_BUILD_TYPE_UPPER}}"
       PONDER_COMPILER_FLAGS)
if(PONDER_MARCH_FLAG)
  string(APPEND PONDER_COMPILER_FLAGS " ${PONDER_MARCH_FLAG}")
endif()
configure_file(common/build_info.h.in ${CMAKE_BINARY_DIR}/common/build_info.h
               @ONLY)

add_subdirectory(proto)
add_subdirectory(common)
add_subdirectory(http)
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
add_subdirectory(cli)
add_subdirectory(examples)

if(PONDER_BUILD_TESTS AND PONDER_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(PONDER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PONDER_FUZZ)
  add_subdirectory(fuzz)
endif()
