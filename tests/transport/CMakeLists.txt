ponder_test(transport_test
  curve_keys_test.cc
  sample_batch_test.cc
  socket_test.cc
  socket_security_test.cc
  validation_test.cc
  zap_handler_test.cc
  LIBS ponder_transport ponder_net ponder_common cppzmq absl::str_format)
