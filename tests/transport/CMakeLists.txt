ponder_test(transport_test
  validation_test.cc
  LIBS ponder_transport ponder_net ponder_common)
