// gym's MountainCar-v0, reproduced bit for bit in float64, with the paper's
// reward as the default.
//
//   MountainCar env(MountainCarOptions{.reward = MountainCarReward::kClassic});
//   env.Reset(/*seed=*/3);
//   absl::StatusOr<StepResult> step = env.Step(2);  // push right
//
// State and observation: position, velocity. Actions: 0 left, 1 none,
// 2 right. Terminated when position >= 0.5 with velocity >= 0.
// Reset(seed) draws the position uniformly in [-0.6, -0.4) from
// std::mt19937_64 (see envs/seeding.h), not gym's numpy generator.
#ifndef PONDER_ENVS_MOUNTAINCAR_H_
#define PONDER_ENVS_MOUNTAINCAR_H_

#include <memory>
#include <string_view>

#include "absl/status/statusor.h"
#include "common/env_config.h"
#include "envs/classic_control.h"
#include "envs/env_registration.h"

namespace ponder {

enum class MountainCarReward {
  kPaper,    // +1 on the step that reaches the goal, -0.005 on every other
  kClassic,  // gym's -1 per step
};

struct MountainCarOptions {
  MountainCarReward reward = MountainCarReward::kPaper;
  int time_limit = 200;  // steps before truncation (gym's)
};

class MountainCar final : public ClassicControlEnvironment<2> {
 public:
  static constexpr int kNumActions = 3;

  explicit MountainCar(const MountainCarOptions& options = {});

  std::string_view name() const override { return "mountaincar"; }
  int num_actions() const override { return kNumActions; }

 private:
  State InitialState(std::mt19937_64* rng) const override;
  StepResult Advance(int action, State* state) const override;

  const MountainCarReward reward_;
};

// Registry factory and description; the options are reward=paper|classic and
// time_limit.
absl::StatusOr<std::unique_ptr<Environment>> MakeMountainCar(
    const EnvConfig& config);
absl::StatusOr<EnvSpec> DescribeMountainCar(const EnvConfig& config);

inline constexpr EnvRegistration kMountainCarRegistration = {
    .name = "mountaincar",
    .state_layout = "position,velocity",
    .paper_exploration = {.c_start = 5.0, .c_end = 0.5, .c_decay_steps = 5000},
    .make = &MakeMountainCar,
    .describe = &DescribeMountainCar};

}  // namespace ponder

#endif  // PONDER_ENVS_MOUNTAINCAR_H_
