// gym's Acrobot-v1, reproduced bit for bit in float64.
//
//   Acrobot env;                        // Acrobot-v1: 500 steps
//   env.Reset(/*seed=*/3);
//   absl::StatusOr<StepResult> step = env.Step(2);  // torque +1
//
// State: theta1, theta2, dtheta1, dtheta2 (the two links' angles and angular
// velocities). Observation: cos theta1, sin theta1, cos theta2, sin theta2,
// dtheta1, dtheta2, each rounded to float32 as gym's is. Actions: torque -1,
// 0, +1 on the joint between the links. Reward -1 per step and 0 on the step
// that ends the episode: terminated when the tip rises more than one link
// length above the pivot (-cos t1 - cos(t1 + t2) > 1). Diagnostics() gives
// the state. Reset(seed) draws each state variable uniformly in [-0.1, 0.1)
// from std::mt19937_64 (see envs/seeding.h) and rounds it to float32, as gym
// rounds its numpy draws.
//
// gym is matched exactly only on three conditions (../shared/reference's
// README): squares through the C library's pow as gym's x**2, glibc's sin
// and cos, and no FMA contraction (envs/CMakeLists.txt).
#ifndef PONDER_ENVS_ACROBOT_H_
#define PONDER_ENVS_ACROBOT_H_

#include <memory>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "common/env_config.h"
#include "envs/classic_control.h"
#include "envs/env_registration.h"

namespace ponder {

struct AcrobotOptions {
  // Steps before truncation: 500 is Acrobot-v1.
  int time_limit = 500;
};

class Acrobot final : public ClassicControlEnvironment<4, 6> {
 public:
  static constexpr int kNumActions = 3;

  explicit Acrobot(const AcrobotOptions& options = {});

  std::string_view name() const override { return "acrobot"; }
  int num_actions() const override { return kNumActions; }
  void Observe(absl::Span<double> out) const final;
  // theta1, theta2, dtheta1, dtheta2.
  std::vector<NamedValue> Diagnostics() const override;

 private:
  State InitialState(std::mt19937_64* rng) const override;
  StepResult Advance(int action, State* state) const override;
};

// Registry factory and description; the option is time_limit.
absl::StatusOr<std::unique_ptr<Environment>> MakeAcrobot(
    const EnvConfig& config);
absl::StatusOr<EnvSpec> DescribeAcrobot(const EnvConfig& config);

// The paper never ran Acrobot: its exploration schedule is CartPole's (the
// same start and end of c), the decay stretched to as many full-length
// episodes as CartPole's 500 steps are (2.5 episodes of 500 steps).
inline constexpr EnvRegistration kAcrobotRegistration = {
    .name = "acrobot",
    .state_layout = "theta1,theta2,dtheta1,dtheta2",
    .paper_exploration = {.c_start = 0.8, .c_end = 0.05, .c_decay_steps = 1250},
    .make = &MakeAcrobot,
    .describe = &DescribeAcrobot};

}  // namespace ponder

#endif  // PONDER_ENVS_ACROBOT_H_
