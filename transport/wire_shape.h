// The sizes both ends of a connection derive from the experiment, so every
// incoming message can be checked against them.
//
//   PONDER_ASSIGN_OR_RETURN(WireShape shape, WireShape::For(config));
//   PolicyValueNetwork::Create(shape.network, seed);
//   socket option ZMQ_MAXMSGSIZE = shape.socket_max_bytes;
#ifndef PONDER_TRANSPORT_WIRE_SHAPE_H_
#define PONDER_TRANSPORT_WIRE_SHAPE_H_

#include <cstddef>

#include "absl/status/statusor.h"
#include "common/experiment_config.h"
#include "net/network.h"

namespace ponder {

struct WireShape {
  NetworkOptions network;      // observation and action counts included
  size_t parameter_count = 0;  // floats in a Weights message
  int max_episode_steps = 0;   // the environment's time limit
  // Larger messages are counted as bad and dropped.
  size_t max_message_bytes = 0;
  // The socket's ZMQ_MAXMSGSIZE: a hard guard well above max_message_bytes
  // (ZeroMQ drops the connection of a peer that exceeds it).
  size_t socket_max_bytes = 0;

  // From the configuration alone (DescribeEnvironment, envs/registry.h:
  // nothing is built); an unknown environment or option is an error naming
  // it.
  static absl::StatusOr<WireShape> For(const ExperimentConfig& config);
};

}  // namespace ponder

#endif  // PONDER_TRANSPORT_WIRE_SHAPE_H_
