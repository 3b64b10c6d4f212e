#include "transport/wire_shape.h"

#include <algorithm>

#include "common/status_macros.h"
#include "envs/registry.h"
#include "net/layout.h"

namespace ponder {

absl::StatusOr<WireShape> WireShape::For(const ExperimentConfig& config) {
  PONDER_ASSIGN_OR_RETURN(const EnvSpec env, DescribeEnvironment(config.env));
  WireShape shape;
  shape.network.observation_size = env.observation_size;
  shape.network.num_actions = env.num_actions;
  shape.network.hidden_units = config.hidden_units;
  shape.network.hidden_layers = config.hidden_layers;
  PONDER_RETURN_IF_ERROR(shape.network.Validate());
  shape.parameter_count = Layout::For(shape.network).parameter_count;
  shape.max_episode_steps = env.max_episode_steps;
  // Upper bounds of the encoded sizes: 5 bytes per packed float plus field
  // overhead; a sample also carries a few scalars (about 40 bytes).
  const size_t weights_bytes = 5 * shape.parameter_count + 64;
  const size_t sample_bytes =
      5 * static_cast<size_t>(shape.network.observation_size +
                              shape.network.num_actions) +
      64;
  const size_t batch_bytes =
      sample_bytes * static_cast<size_t>(shape.max_episode_steps + 1) + 256;
  shape.max_message_bytes =
      std::max<size_t>(std::max(weights_bytes, batch_bytes), 64 * 1024);
  shape.socket_max_bytes = 4 * shape.max_message_bytes;
  return shape;
}

}  // namespace ponder
