# Google Benchmark executables: `build/bench/<name>`.
function(ponder_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE benchmark::benchmark)
endfunction()
