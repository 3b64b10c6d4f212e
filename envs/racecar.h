// PyBullet's discrete RaceCar task (RacecarGymEnv(isDiscrete=True)) on
// Bullet: drive a small car to a ball.
//
//   RaceCar env(RaceCarOptions{.episode = RaceCarEpisode::kUpstream});
//   env.Reset(/*seed=*/3);            // ball 5-7 m away, car settled
//   absl::StatusOr<StepResult> step = env.Step(7);  // forward, straight
//
// Actions: a = 3 * (fwd + 1) + s with fwd in {-1, 0, 1} (0 brakes) and s in
// {0: right, 1: straight, 2: left}. Each step runs 50 physics steps of 0.01 s.
// Observation: the ball's (x, y) in the car's base frame, rounded to float32
// as PyBullet returns it. Reward: minus the chassis-to-ball distance after
// the step. Nothing terminates; episodes end by truncation, either after
// time_limit steps (paper, default 20) or, upstream, when the physics-step
// counter passes 1000 (21 steps, the last of 2 physics steps).
//
// The car is a btRaycastVehicle calibrated to the original (see
// envs/racecar_world.h); snapshots restore it exactly.
#ifndef PONDER_ENVS_RACECAR_H_
#define PONDER_ENVS_RACECAR_H_

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "common/env_config.h"
#include "envs/env_registration.h"
#include "envs/environment.h"
#include "envs/racecar_world.h"

namespace ponder {

enum class RaceCarEpisode {
  kPaper,     // time_limit env steps of 50 physics steps each
  kUpstream,  // until the physics-step counter passes 1000
};

struct RaceCarOptions {
  RaceCarEpisode episode = RaceCarEpisode::kPaper;
  // Steps per episode under the paper's rule; the upstream rule fixes 21.
  int time_limit = 20;
  // The car's calibration; only a recalibration (bench/racecar_fit) changes
  // it, and the registry always uses the defaults.
  RaceCarParams car;
};

class RaceCar final : public Environment {
 public:
  static constexpr int kObservationSize = 2;
  static constexpr int kNumActions = 9;

  explicit RaceCar(const RaceCarOptions& options = {});

  std::string_view name() const override { return "racecar"; }
  int observation_size() const override { return kObservationSize; }
  int num_actions() const override { return kNumActions; }
  int time_limit() const override { return time_limit_; }
  int elapsed_steps() const override { return steps_; }

  // Places the ball as the original does: distance 5 + 2 u1, bearing
  // 2 pi u2 from the y axis, u drawn from std::mt19937_64(seed).
  void Reset(uint64_t seed) override;
  // initial_state = ball (x, y) in metres, at most 1000 m from the origin.
  absl::Status ResetTo(absl::Span<const double> initial_state) override;
  absl::StatusOr<StepResult> Step(int action) override;
  void Observe(absl::Span<double> out) const override;

  Snapshot Save() const override;
  absl::Status Restore(const Snapshot& snapshot) override;

  // x, y, yaw of the car's base (centre of mass, world frame), and ball_x,
  // ball_y (ball centre, world frame).
  std::vector<NamedValue> Diagnostics() const override;

 private:
  void Start(double ball_x, double ball_y);

  const RaceCarEpisode episode_;
  const int time_limit_;
  const uint64_t owner_;
  RaceCarWorld world_;
  int steps_ = 0;
  int physics_steps_ = 0;  // the upstream episode counter
  bool done_ = false;
};

// Registry factory and description; options episode=paper|upstream and
// time_limit (paper only).
absl::StatusOr<std::unique_ptr<Environment>> MakeRaceCar(
    const EnvConfig& config);
absl::StatusOr<EnvSpec> DescribeRaceCar(const EnvConfig& config);

inline constexpr EnvRegistration kRaceCarRegistration = {
    .name = "racecar",
    .state_layout = "ball x,y",
    .paper_exploration = {.c_start = 1.0, .c_end = 0.05, .c_decay_steps = 1500},
    .make = &MakeRaceCar,
    .describe = &DescribeRaceCar};

}  // namespace ponder

#endif  // PONDER_ENVS_RACECAR_H_
