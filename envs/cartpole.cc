#include "envs/cartpole.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "envs/options.h"
#include "envs/seeding.h"

namespace ponder {
namespace {

// gym's constants, derived the way gym derives them so that every rounding
// matches (e.g. the total mass is 1.0 + 0.1, not the literal 1.1).
constexpr double kGravity = 9.8;
constexpr double kMassCart = 1.0;
constexpr double kMassPole = 0.1;
constexpr double kTotalMass = kMassPole + kMassCart;
constexpr double kLength = 0.5;  // half the pole's length
constexpr double kPoleMassLength = kMassPole * kLength;
constexpr double kForceMag = 10.0;
constexpr double kTau = 0.02;
constexpr double kThetaThreshold = 12 * 2 * M_PI / 360;
constexpr double kXThreshold = 2.4;

EnvConfig Resolved(const CartPoleOptions& options) {
  return {"cartpole", {{"time_limit", absl::StrCat(options.time_limit)}}};
}

absl::StatusOr<CartPoleOptions> OptionsFrom(const EnvConfig& config) {
  PONDER_RETURN_IF_ERROR(CheckOptionNames(config, {"time_limit"}));
  CartPoleOptions options;
  PONDER_ASSIGN_OR_RETURN(options.time_limit,
                          IntOption(config, "time_limit", options.time_limit,
                                    /*min=*/1, /*max=*/kMaxTimeLimit));
  return options;
}

}  // namespace

CartPole::CartPole(const CartPoleOptions& options)
    : ClassicControlEnvironment(options.time_limit,
                                SnapshotOwner(Resolved(options))) {}

CartPole::State CartPole::InitialState(std::mt19937_64* rng) const {
  State state;
  for (double& value : state) value = UniformDouble(rng, -0.05, 0.05);
  return state;
}

// gym 0.26's CartPoleEnv.step with the Euler integrator. Keep the grouping of
// every expression: it is gym's left-to-right evaluation, and regrouping
// changes the last bits.
StepResult CartPole::Advance(int action, State* state) const {
  auto& [x, x_dot, theta, theta_dot] = *state;
  const double force = action == 1 ? kForceMag : -kForceMag;
  const double costheta = std::cos(theta);
  const double sintheta = std::sin(theta);
  const double temp =
      (force + kPoleMassLength * (theta_dot * theta_dot) * sintheta) /
      kTotalMass;
  const double thetaacc =
      (kGravity * sintheta - costheta * temp) /
      (kLength * (4.0 / 3.0 - kMassPole * (costheta * costheta) / kTotalMass));
  const double xacc = temp - kPoleMassLength * thetaacc * costheta / kTotalMass;
  x = x + kTau * x_dot;
  x_dot = x_dot + kTau * xacc;
  theta = theta + kTau * theta_dot;
  theta_dot = theta_dot + kTau * thetaacc;

  StepResult result;
  result.reward = 1.0;
  result.terminated = x < -kXThreshold || x > kXThreshold ||
                      theta < -kThetaThreshold || theta > kThetaThreshold;
  return result;
}

absl::StatusOr<std::unique_ptr<Environment>> MakeCartPole(
    const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(const CartPoleOptions options, OptionsFrom(config));
  return std::make_unique<CartPole>(options);
}

absl::StatusOr<EnvSpec> DescribeCartPole(const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(const CartPoleOptions options, OptionsFrom(config));
  // gym's observation space: twice the termination thresholds for x and
  // theta (a sample's state is one before termination), free velocities.
  const Interval free;
  return EnvSpec{
      .observation_size = CartPole::kObservationSize,
      .num_actions = CartPole::kNumActions,
      .max_episode_steps = options.time_limit,
      .observation_bounds = {{-2 * kXThreshold, 2 * kXThreshold},
                             free,
                             {-2 * kThetaThreshold, 2 * kThetaThreshold},
                             free},
      .reward = {1.0, 1.0}};
}

}  // namespace ponder
