ponder_test(common_test
  checksum_test.cc
  clock_test.cc
  file_lock_test.cc
  file_util_test.cc
  json_test.cc
  log_test.cc
  rate_limited_log_test.cc
  shortest_decimal_test.cc
  LIBS ponder_common absl::strings)
