# The actor/learner transport: ZeroMQ sockets carrying validated Envelopes.
add_library(ponder_transport
  connection_guard.cc
  convert.cc
  curve_keys.cc
  protobuf_log.cc
  sample_batch.cc
  socket.cc
  validation.cc
  wire_shape.cc
  zap_handler.cc
)
# The headers carry protobuf messages, zmq sockets, cost profiles and
# network shapes.
target_link_libraries(ponder_transport
  PUBLIC ponder_base ponder_proto ponder_common ponder_settings ponder_budget
  ponder_envs ponder_net cppzmq absl::status absl::statusor absl::strings
  PRIVATE absl::time)
