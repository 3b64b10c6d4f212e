// gym's CartPole (v0 and v1), reproduced bit for bit in float64.
//
//   CartPole env(CartPoleOptions{.time_limit = 500});  // CartPole-v1
//   env.Reset(/*seed=*/3);
//   absl::StatusOr<StepResult> step = env.Step(1);  // push right
//
// State and observation: x, x_dot, theta, theta_dot. Actions: 0 pushes left,
// 1 right. Reward +1 per step; terminated when |x| > 2.4 or |theta| > 12 deg.
// Reset(seed) draws each variable uniformly in [-0.05, 0.05) from
// std::mt19937_64 (see envs/seeding.h), not gym's numpy generator.
#ifndef PONDER_ENVS_CARTPOLE_H_
#define PONDER_ENVS_CARTPOLE_H_

#include <memory>
#include <string_view>

#include "absl/status/statusor.h"
#include "common/env_config.h"
#include "envs/classic_control.h"
#include "envs/env_registration.h"

namespace ponder {

struct CartPoleOptions {
  // Steps before truncation: 200 is CartPole-v0 (the paper's), 500 is v1.
  int time_limit = 200;
};

class CartPole final : public ClassicControlEnvironment<4> {
 public:
  static constexpr int kNumActions = 2;

  explicit CartPole(const CartPoleOptions& options = {});

  std::string_view name() const override { return "cartpole"; }
  int num_actions() const override { return kNumActions; }

 private:
  State InitialState(std::mt19937_64* rng) const override;
  StepResult Advance(int action, State* state) const override;
};

// Registry factory and description; the option is time_limit.
absl::StatusOr<std::unique_ptr<Environment>> MakeCartPole(
    const EnvConfig& config);
absl::StatusOr<EnvSpec> DescribeCartPole(const EnvConfig& config);

inline constexpr EnvRegistration kCartPoleRegistration = {
    .name = "cartpole",
    .state_layout = "x,x_dot,theta,theta_dot",
    .paper_exploration = {.c_start = 0.8, .c_end = 0.05, .c_decay_steps = 500},
    .make = &MakeCartPole,
    .describe = &DescribeCartPole};

}  // namespace ponder

#endif  // PONDER_ENVS_CARTPOLE_H_
