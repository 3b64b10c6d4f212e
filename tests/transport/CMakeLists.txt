ponder_test(transport_test
  convert_test.cc
  sample_batch_test.cc
  socket_test.cc
  validation_test.cc
  LIBS ponder_transport ponder_net ponder_common)
