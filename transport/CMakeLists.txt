# The actor/learner transport: ZeroMQ sockets carrying validated Envelopes.
add_library(ponder_transport
  convert.cc
  curve_keys.cc
  sample_batch.cc
  socket.cc
  validation.cc
  wire_shape.cc
  zap_handler.cc
)
# The headers carry protobuf messages, zmq sockets, cost profiles, network
# shapes and episode players' resume points.
target_link_libraries(ponder_transport
  PUBLIC ponder_base ponder_proto ponder_common ponder_settings ponder_costs ponder_envs
  ponder_net ponder_actor cppzmq absl::status absl::statusor absl::strings
  PRIVATE absl::time)
