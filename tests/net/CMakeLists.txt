ponder_test(net_test
  checkpoint_test.cc
  dense_test.cc
  gradients_test.cc
  network_test.cc
  trainer_test.cc
  LIBS ponder_net ponder_common)
