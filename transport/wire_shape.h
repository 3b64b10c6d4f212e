// The sizes and ranges both ends of a connection derive from the experiment,
// so every incoming message can be checked against them: by shape (sizes
// that match the environment and network) and by meaning (numbers that
// honest play of this environment can produce).
//
//   PONDER_ASSIGN_OR_RETURN(WireShape shape, WireShape::For(config));
//   PolicyValueNetwork::Create(shape.network, seed);
//   socket option ZMQ_MAXMSGSIZE = shape.socket_max_bytes;
//
// The message size limit is a constant, so no setting (e.g. --time_limit)
// can raise it: an episode longer than one message's worth of samples
// travels in several SampleBatch parts (transport/sample_batch.h).
#ifndef PONDER_TRANSPORT_WIRE_SHAPE_H_
#define PONDER_TRANSPORT_WIRE_SHAPE_H_

#include <cstddef>
#include <vector>

#include "absl/status/statusor.h"
#include "envs/environment.h"
#include "net/network.h"
#include "settings/experiment_config.h"

namespace ponder {

// Larger messages are counted as bad and dropped. Enough for the weights of
// a network of about 1.6 million parameters; WireShape::For refuses a
// configuration whose weights would not fit.
inline constexpr size_t kMaxMessageBytes = size_t{8} << 20;
// The socket's ZMQ_MAXMSGSIZE, a hard guard above kMaxMessageBytes so that a
// message just above the limit is counted rather than silently cut off
// (ZeroMQ drops the connection of a peer that exceeds it).
inline constexpr size_t kSocketMaxBytes = 2 * kMaxMessageBytes;
// An observation value no environment produces, standing in for the
// unbounded sides of an observation space.
inline constexpr double kMaxObservationMagnitude = 1e6;
// How far beyond the range of returns a search value target may lie. With
// the paper's gamma = 1 and no time limit in the search, its targets drift
// well outside that range (docs/reproduction.md: CartPole values five times
// the longest possible return within 100 episodes); the bound only keeps
// numbers a loss can square.
inline constexpr double kSearchValueHeadroom = 1000.0;

struct WireShape {
  NetworkOptions network;      // observation and action counts included
  size_t parameter_count = 0;  // floats in a Weights message
  int max_episode_steps = 0;   // the environment's time limit
  size_t max_message_bytes = kMaxMessageBytes;
  size_t socket_max_bytes = kSocketMaxBytes;
  // The most samples one SampleBatch may carry within max_message_bytes.
  int max_part_samples = 0;

  // The environment's ranges with a small slack for float rounding; an
  // unbounded side of an observation becomes +-kMaxObservationMagnitude.
  std::vector<Interval> observation_bounds;
  Interval reward;  // one step's
  // A sample's value: the range of returns over max_episode_steps (always
  // including 0) widened by kSearchValueHeadroom times its width.
  Interval value;
  // Return targets (finished episodes) are checked exactly against the
  // rewards left in the episode (transport/validation.h ValidateEpisode).
  ValueTarget value_target = ValueTarget::kSearch;

  // From the configuration alone (DescribeEnvironment, envs/registry.h:
  // nothing is built); an unknown environment or option is an error naming
  // it, and so is a network whose weights do not fit in a message.
  static absl::StatusOr<WireShape> For(const ExperimentConfig& config);
};

}  // namespace ponder

#endif  // PONDER_TRANSPORT_WIRE_SHAPE_H_
