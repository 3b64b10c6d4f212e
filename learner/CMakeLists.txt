add_library(ponder_learner
  replay_buffer.cc
  training_pass.cc
)
target_link_libraries(ponder_learner PUBLIC ponder_net ponder_proto cppzmq
  ponder_common absl::status absl::statusor absl::strings absl::span)
