#include "envs/mountaincar.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "envs/options.h"
#include "envs/seeding.h"

namespace ponder {
namespace {

constexpr double kMinPosition = -1.2;
constexpr double kMaxPosition = 0.6;
constexpr double kMaxSpeed = 0.07;
constexpr double kGoalPosition = 0.5;
constexpr double kGoalVelocity = 0.0;
constexpr double kForce = 0.001;
constexpr double kGravity = 0.0025;
constexpr double kPaperGoalReward = 1.0;
constexpr double kPaperStepReward = -0.005;

const char* RewardName(MountainCarReward reward) {
  return reward == MountainCarReward::kPaper ? "paper" : "classic";
}

EnvConfig Resolved(const MountainCarOptions& options) {
  return {"mountaincar",
          {{"reward", RewardName(options.reward)},
           {"time_limit", absl::StrCat(options.time_limit)}}};
}

absl::StatusOr<MountainCarOptions> OptionsFrom(const EnvConfig& config) {
  PONDER_RETURN_IF_ERROR(CheckOptionNames(config, {"reward", "time_limit"}));
  MountainCarOptions options;
  PONDER_ASSIGN_OR_RETURN(
      const std::string reward,
      ChoiceOption(config, "reward", RewardName(options.reward),
                   {"paper", "classic"}));
  options.reward = reward == "paper" ? MountainCarReward::kPaper
                                     : MountainCarReward::kClassic;
  PONDER_ASSIGN_OR_RETURN(options.time_limit,
                          IntOption(config, "time_limit", options.time_limit,
                                    /*min=*/1, /*max=*/kMaxTimeLimit));
  return options;
}

}  // namespace

MountainCar::MountainCar(const MountainCarOptions& options)
    : ClassicControlEnvironment(options.time_limit,
                                SnapshotOwner(Resolved(options))),
      reward_(options.reward) {}

MountainCar::State MountainCar::InitialState(std::mt19937_64* rng) const {
  return {UniformDouble(rng, -0.6, -0.4), 0.0};
}

// gym 0.26's MountainCarEnv.step, in its order of operations.
StepResult MountainCar::Advance(int action, State* state) const {
  auto& [position, velocity] = *state;
  velocity += (action - 1) * kForce + std::cos(3 * position) * (-kGravity);
  velocity = std::clamp(velocity, -kMaxSpeed, kMaxSpeed);
  position += velocity;
  position = std::clamp(position, kMinPosition, kMaxPosition);
  if (position == kMinPosition && velocity < 0) velocity = 0;

  StepResult result;
  result.terminated = position >= kGoalPosition && velocity >= kGoalVelocity;
  if (reward_ == MountainCarReward::kClassic) {
    result.reward = -1.0;
  } else {
    result.reward = result.terminated ? kPaperGoalReward : kPaperStepReward;
  }
  return result;
}

absl::StatusOr<std::unique_ptr<Environment>> MakeMountainCar(
    const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(const MountainCarOptions options,
                          OptionsFrom(config));
  return std::make_unique<MountainCar>(options);
}

absl::StatusOr<EnvSpec> DescribeMountainCar(const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(const MountainCarOptions options,
                          OptionsFrom(config));
  // Step clips position and speed to these, as gym's observation space.
  return EnvSpec{.observation_size = MountainCar::kObservationSize,
                 .num_actions = MountainCar::kNumActions,
                 .max_episode_steps = options.time_limit,
                 .observation_bounds = {{kMinPosition, kMaxPosition},
                                        {-kMaxSpeed, kMaxSpeed}},
                 .reward = options.reward == MountainCarReward::kClassic
                               ? Interval{-1.0, -1.0}
                               : Interval{kPaperStepReward, kPaperGoalReward}};
}

}  // namespace ponder
