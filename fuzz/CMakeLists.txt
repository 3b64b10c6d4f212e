# libFuzzer targets for what Ponder reads from outside (-DPONDER_FUZZ=ON,
# clang only): envelope_fuzzer (network messages: transport/validation.h),
# checkpoint_fuzzer (net/checkpoint.h through Trainer::LoadCheckpoint) and
# run_files_fuzzer (rundir/run_reader.h, common/json.h). Such a tree builds
# with ASan, UBSan and coverage; build only the fuzzers in it:
#
#   cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
#     -DCMAKE_CXX_COMPILER=clang++-14 -DPONDER_FUZZ=ON
#   cmake --build build-fuzz --target ponder_fuzzers
#   ctest --test-dir build-fuzz -L fuzz --output-on-failure
#
# The tests (label fuzz) write the seed corpus with ponder_fuzz_corpus
# (make_corpus.cc) and run each target a fixed number of times from seed 1
# (run_fuzzer.sh): the same build runs the same inputs, and any crash fails.
# To fuzz for longer by hand:
#   build-fuzz/fuzz/envelope_fuzzer -max_total_time=600 NEW_DIR \
#     build-fuzz/fuzz/corpus/envelope

add_executable(ponder_fuzz_corpus make_corpus.cc)
target_link_libraries(ponder_fuzz_corpus PRIVATE ponder_base
  ponder_testing_envelopes ponder_common ponder_net ponder_rundir
  ponder_transport absl::strings)

# Executions per target in the tests: a minute or two each on this
# project's 2-core machine under load (each test prints its count and rate).
set(PONDER_FUZZ_RUNS_envelope 200000)
set(PONDER_FUZZ_RUNS_checkpoint 30000)
set(PONDER_FUZZ_RUNS_run_files 30000)

add_custom_target(ponder_fuzzers)
add_dependencies(ponder_fuzzers ponder_fuzz_corpus)
set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus)
add_test(NAME fuzz_corpus COMMAND ponder_fuzz_corpus ${corpus})
set_tests_properties(fuzz_corpus PROPERTIES
  LABELS fuzz FIXTURES_SETUP fuzz_corpus)

foreach(target envelope checkpoint run_files)
  add_executable(${target}_fuzzer ${target}_fuzzer.cc)
  target_compile_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
  add_dependencies(ponder_fuzzers ${target}_fuzzer)
  add_test(NAME ${target}_fuzzer
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh
      $<TARGET_FILE:${target}_fuzzer> ${PONDER_FUZZ_RUNS_${target}}
      ${corpus}/${target} ${CMAKE_CURRENT_BINARY_DIR}/found/${target})
  set_tests_properties(${target}_fuzzer PROPERTIES
    LABELS fuzz FIXTURES_REQUIRED fuzz_corpus TIMEOUT 900)
endforeach()
target_link_libraries(envelope_fuzzer PRIVATE ponder_base ponder_transport
  ponder_learner_process ponder_common)
target_link_libraries(checkpoint_fuzzer PRIVATE ponder_base ponder_net
  ponder_transport ponder_common)
target_link_libraries(run_files_fuzzer PRIVATE ponder_base ponder_rundir
  ponder_common)
