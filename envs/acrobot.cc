#include "envs/acrobot.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "envs/options.h"
#include "envs/seeding.h"

namespace ponder {
namespace {

// gym 0.26.2's AcrobotEnv constants (book dynamics, no torque noise).
constexpr double kDt = 0.2;
constexpr double kLinkLength1 = 1.0;
constexpr double kLinkMass1 = 1.0;
constexpr double kLinkMass2 = 1.0;
constexpr double kLinkComPos1 = 0.5;
constexpr double kLinkComPos2 = 0.5;
constexpr double kLinkMoi = 1.0;
constexpr double kGravity = 9.8;
constexpr double kMaxVel1 = 4 * M_PI;
constexpr double kMaxVel2 = 9 * M_PI;
constexpr double kTorques[Acrobot::kNumActions] = {-1.0, 0.0, +1.0};

// gym's x**2 on a numpy float calls the C library's pow(x, 2.0), which is
// not always correctly rounded; compilers turn a visible pow(x, 2.0) into
// x * x, so the exponent is read from a volatile.
double Square(double x) {
  static volatile double two = 2.0;
  return std::pow(x, two);
}

// The augmented state of gym's rk4: the four state variables and the torque
// (whose derivative is 0).
struct Augmented {
  double theta1, theta2, dtheta1, dtheta2, torque;
};

// gym's _dsdt. Keep every expression's grouping: it is gym's left-to-right
// evaluation, and regrouping changes the last bits. The constants' squares
// are exact either way.
Augmented Derivatives(const Augmented& s) {
  constexpr double m1 = kLinkMass1, m2 = kLinkMass2, l1 = kLinkLength1,
                   lc1 = kLinkComPos1, lc2 = kLinkComPos2, i1 = kLinkMoi,
                   i2 = kLinkMoi, g = kGravity;
  const double d1 =
      m1 * (lc1 * lc1) +
      m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * std::cos(s.theta2)) + i1 + i2;
  const double d2 = m2 * (lc2 * lc2 + l1 * lc2 * std::cos(s.theta2)) + i2;
  const double phi2 = m2 * lc2 * g * std::cos(s.theta1 + s.theta2 - M_PI / 2.0);
  const double phi1 =
      -m2 * l1 * lc2 * Square(s.dtheta2) * std::sin(s.theta2) -
      2 * m2 * l1 * lc2 * s.dtheta2 * s.dtheta1 * std::sin(s.theta2) +
      (m1 * lc1 + m2 * l1) * g * std::cos(s.theta1 - M_PI / 2) + phi2;
  const double ddtheta2 =
      (s.torque + d2 / d1 * phi1 -
       m2 * l1 * lc2 * Square(s.dtheta1) * std::sin(s.theta2) - phi2) /
      (m2 * (lc2 * lc2) + i2 - Square(d2) / d1);
  const double ddtheta1 = -(d2 * ddtheta2 + phi1) / d1;
  return {s.dtheta1, s.dtheta2, ddtheta1, ddtheta2, 0.0};
}

// y + h * k, element by element, as numpy's array expression.
Augmented Plus(const Augmented& y, double h, const Augmented& k) {
  return {y.theta1 + h * k.theta1, y.theta2 + h * k.theta2,
          y.dtheta1 + h * k.dtheta1, y.dtheta2 + h * k.dtheta2,
          y.torque + h * k.torque};
}

// gym's rk4 over t = [0, dt]: one classic Runge-Kutta step, the weighted sum
// grouped as numpy evaluates y0 + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4).
Augmented Rk4Step(const Augmented& y0) {
  const double dt = kDt - 0.0;
  const double dt2 = dt / 2.0;
  const Augmented k1 = Derivatives(y0);
  const Augmented k2 = Derivatives(Plus(y0, dt2, k1));
  const Augmented k3 = Derivatives(Plus(y0, dt2, k2));
  const Augmented k4 = Derivatives(Plus(y0, dt, k3));
  const double w = dt / 6.0;
  auto sum = [](double a, double b, double c, double d) {
    return a + 2 * b + 2 * c + d;
  };
  return {y0.theta1 + w * sum(k1.theta1, k2.theta1, k3.theta1, k4.theta1),
          y0.theta2 + w * sum(k1.theta2, k2.theta2, k3.theta2, k4.theta2),
          y0.dtheta1 + w * sum(k1.dtheta1, k2.dtheta1, k3.dtheta1, k4.dtheta1),
          y0.dtheta2 + w * sum(k1.dtheta2, k2.dtheta2, k3.dtheta2, k4.dtheta2),
          y0.torque};
}

// gym's wrap into [low, high], by whole turns.
double Wrap(double x, double low, double high) {
  const double diff = high - low;
  while (x > high) x = x - diff;
  while (x < low) x = x + diff;
  return x;
}

// gym's bound: Python's min(max(x, low), high).
double Bound(double x, double low, double high) {
  const double at_least_low = low > x ? low : x;
  return high < at_least_low ? high : at_least_low;
}

double RoundToFloat(double x) { return static_cast<float>(x); }

EnvConfig Resolved(const AcrobotOptions& options) {
  return {"acrobot", {{"time_limit", absl::StrCat(options.time_limit)}}};
}

absl::StatusOr<AcrobotOptions> OptionsFrom(const EnvConfig& config) {
  PONDER_RETURN_IF_ERROR(CheckOptionNames(config, {"time_limit"}));
  AcrobotOptions options;
  PONDER_ASSIGN_OR_RETURN(options.time_limit,
                          IntOption(config, "time_limit", options.time_limit,
                                    /*min=*/1, /*max=*/kMaxTimeLimit));
  return options;
}

}  // namespace

Acrobot::Acrobot(const AcrobotOptions& options)
    : ClassicControlEnvironment(options.time_limit,
                                SnapshotOwner(Resolved(options))) {}

Acrobot::State Acrobot::InitialState(std::mt19937_64* rng) const {
  State state;
  for (double& value : state) {
    value = RoundToFloat(UniformDouble(rng, -0.1, 0.1));
  }
  return state;
}

StepResult Acrobot::Advance(int action, State* state) const {
  auto& [theta1, theta2, dtheta1, dtheta2] = *state;
  const Augmented next =
      Rk4Step({theta1, theta2, dtheta1, dtheta2, kTorques[action]});
  theta1 = Wrap(next.theta1, -M_PI, M_PI);
  theta2 = Wrap(next.theta2, -M_PI, M_PI);
  dtheta1 = Bound(next.dtheta1, -kMaxVel1, kMaxVel1);
  dtheta2 = Bound(next.dtheta2, -kMaxVel2, kMaxVel2);

  StepResult result;
  result.terminated = -std::cos(theta1) - std::cos(theta2 + theta1) > 1.0;
  result.reward = result.terminated ? 0.0 : -1.0;
  return result;
}

void Acrobot::Observe(absl::Span<double> out) const {
  const State& s = state();
  out[0] = RoundToFloat(std::cos(s[0]));
  out[1] = RoundToFloat(std::sin(s[0]));
  out[2] = RoundToFloat(std::cos(s[1]));
  out[3] = RoundToFloat(std::sin(s[1]));
  out[4] = RoundToFloat(s[2]);
  out[5] = RoundToFloat(s[3]);
}

std::vector<NamedValue> Acrobot::Diagnostics() const {
  const State& s = state();
  return {
      {"theta1", s[0]}, {"theta2", s[1]}, {"dtheta1", s[2]}, {"dtheta2", s[3]}};
}

absl::StatusOr<std::unique_ptr<Environment>> MakeAcrobot(
    const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(const AcrobotOptions options, OptionsFrom(config));
  return std::make_unique<Acrobot>(options);
}

absl::StatusOr<EnvSpec> DescribeAcrobot(const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(const AcrobotOptions options, OptionsFrom(config));
  // gym's observation space, its float32 bounds read back as doubles (the
  // observation is rounded to float32 too, so it never passes them).
  const Interval unit{-1.0, 1.0};
  return EnvSpec{
      .observation_size = Acrobot::kObservationSize,
      .num_actions = Acrobot::kNumActions,
      .max_episode_steps = options.time_limit,
      .observation_bounds = {unit,
                             unit,
                             unit,
                             unit,
                             {-RoundToFloat(kMaxVel1), RoundToFloat(kMaxVel1)},
                             {-RoundToFloat(kMaxVel2), RoundToFloat(kMaxVel2)}},
      .reward = {-1.0, 0.0}};
}

}  // namespace ponder
