# The third-party libraries themselves: found, linked and behaving as the
# rest of the code assumes.
ponder_test(toolchain_test toolchain_test.cc
  LIBS ponder_proto cppzmq Eigen3::Eigen PkgConfig::BULLET absl::status
  absl::strings)
