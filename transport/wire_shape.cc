#include "transport/wire_shape.h"

#include <algorithm>
#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "envs/registry.h"
#include "net/layout.h"

namespace ponder {
namespace {

constexpr double kRelativeSlack = 1e-5;
// Upper bounds of the encoded sizes: 5 bytes per packed float plus field
// overhead; a sample also carries a few scalars (about 40 bytes), a batch
// its header, result and counts (well under 1 KiB).
constexpr size_t kWeightsOverheadBytes = 64;
constexpr size_t kSampleOverheadBytes = 64;
constexpr size_t kBatchOverheadBytes = 1024;

double Slack(double value) {
  return kRelativeSlack * std::max(1.0, std::abs(value));
}

// Widened so that float32 rounding never makes an honest number a refusal.
Interval WithSlack(const Interval& interval) {
  return {interval.low - Slack(interval.low),
          interval.high + Slack(interval.high)};
}

}  // namespace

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

  const size_t weights_bytes =
      5 * shape.parameter_count + kWeightsOverheadBytes;
  if (weights_bytes > kMaxMessageBytes) {
    return absl::InvalidArgumentError(absl::StrCat(
        "a network of ", config.hidden_layers, " x ", config.hidden_units,
        " hidden units has ", shape.parameter_count,
        " parameters, whose weights (up to ", weights_bytes,
        " bytes) exceed the message size limit of ", kMaxMessageBytes,
        " bytes; choose fewer --hidden_units or --hidden_layers"));
  }
  const size_t sample_bytes =
      5 * static_cast<size_t>(shape.network.observation_size +
                              shape.network.num_actions) +
      kSampleOverheadBytes;
  shape.max_part_samples =
      static_cast<int>((kMaxMessageBytes - kBatchOverheadBytes) / sample_bytes);

  for (const Interval& bounds : env.observation_bounds) {
    const Interval widened = WithSlack(bounds);
    shape.observation_bounds.push_back(
        {std::max(widened.low, -kMaxObservationMagnitude),
         std::min(widened.high, kMaxObservationMagnitude)});
  }
  shape.reward = WithSlack(env.reward);
  const double steps = env.max_episode_steps;
  const Interval returns = {std::min(0.0, env.reward.low) * steps,
                            std::max(0.0, env.reward.high) * steps};
  const double headroom =
      kSearchValueHeadroom * std::max(1.0, returns.high - returns.low);
  shape.value = {returns.low - headroom, returns.high + headroom};
  shape.value_target = config.value_target;
  return shape;
}

}  // namespace ponder
