#include "envs/racecar.h"

#include <cmath>
#include <random>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "envs/options.h"
#include "envs/seeding.h"

namespace ponder {
namespace {

constexpr int kPhysicsStepsPerStep = 50;
// The upstream episode ends once this many physics steps have been counted.
constexpr int kUpstreamPhysicsLimit = 1000;
constexpr int kUpstreamSteps = 21;
constexpr double kMaxBallDistance = 1000.0;
// A generous bound on how much farther apart car and ball get in one step
// (0.5 s): twenty times the car's top speed of 1 m/s, which also covers a
// ball knocked away by it.
constexpr double kMaxGapGrowthPerStep = 10.0;
// The reward is positive only while the chassis penetrates the ball, by less
// than the ball's diameter.
constexpr double kMaxPenetration = 1.0;
// racecarGymEnv.py's own approximation of pi.
constexpr double kBallPi = 3.1415925438;
constexpr double kSteerTargets[3] = {-0.3, 0.0, 0.3};  // 0.5 * (-0.6, 0, 0.6)

// Values in a snapshot after the world's.
constexpr int kSnapshotSize = RaceCarWorld::kStateSize + 3;

int TimeLimit(const RaceCarOptions& options) {
  return options.episode == RaceCarEpisode::kUpstream ? kUpstreamSteps
                                                      : options.time_limit;
}

EnvConfig Resolved(const RaceCarOptions& options) {
  return {"racecar",
          {{"episode", options.episode == RaceCarEpisode::kUpstream ? "upstream"
                                                                    : "paper"},
           {"time_limit", absl::StrCat(TimeLimit(options))}}};
}

bool IsCount(double value, double max) {
  return value >= 0 && value <= max && value == std::trunc(value);
}

absl::StatusOr<RaceCarOptions> OptionsFrom(const EnvConfig& config) {
  PONDER_RETURN_IF_ERROR(CheckOptionNames(config, {"episode", "time_limit"}));
  RaceCarOptions options;
  PONDER_ASSIGN_OR_RETURN(
      const std::string episode,
      ChoiceOption(config, "episode", "paper", {"paper", "upstream"}));
  if (episode == "upstream") {
    if (config.options.count("time_limit") > 0) {
      return absl::InvalidArgumentError(
          "racecar option time_limit applies only to episode=paper (the "
          "upstream rule always runs 21 steps)");
    }
    options.episode = RaceCarEpisode::kUpstream;
  }
  PONDER_ASSIGN_OR_RETURN(options.time_limit,
                          IntOption(config, "time_limit", options.time_limit,
                                    /*min=*/1, /*max=*/kMaxTimeLimit));
  return options;
}

}  // namespace

RaceCar::RaceCar(const RaceCarOptions& options)
    : episode_(options.episode),
      time_limit_(TimeLimit(options)),
      owner_(SnapshotOwner(Resolved(options))),
      world_(options.car) {
  Reset(0);
}

void RaceCar::Reset(uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double u1 = Uniform01(&rng);
  const double u2 = Uniform01(&rng);
  const double distance = 5.0 + 2.0 * u1;
  const double bearing = 2.0 * kBallPi * u2;
  Start(distance * std::sin(bearing), distance * std::cos(bearing));
}

absl::Status RaceCar::ResetTo(absl::Span<const double> initial_state) {
  if (initial_state.size() != 2) {
    return absl::InvalidArgumentError(
        absl::StrCat("racecar: initial state needs 2 values (ball x, y), got ",
                     initial_state.size()));
  }
  for (int i = 0; i < 2; ++i) {
    if (!std::isfinite(initial_state[i]) ||
        std::abs(initial_state[i]) > kMaxBallDistance) {
      return absl::InvalidArgumentError(absl::StrCat(
          "racecar: initial ball coordinate ", i, " = ", initial_state[i],
          " is not a finite value within ", kMaxBallDistance, " m"));
    }
  }
  Start(initial_state[0], initial_state[1]);
  return absl::OkStatus();
}

void RaceCar::Start(double ball_x, double ball_y) {
  world_.Reset(ball_x, ball_y);
  steps_ = 0;
  physics_steps_ = 0;
  done_ = false;
}

absl::StatusOr<StepResult> RaceCar::Step(int action) {
  if (done_) {
    return absl::FailedPreconditionError(
        "racecar: step after the episode ended (reset first)");
  }
  if (action < 0 || action >= kNumActions) {
    return absl::InvalidArgumentError(absl::StrCat(
        "racecar: action ", action, " outside [0, ", kNumActions, ")"));
  }
  const int fwd = action / 3 - 1;
  const double steering_target = kSteerTargets[action % 3];
  world_.PurgeCaches();
  bool counter_passed = false;
  for (int i = 0; i < kPhysicsStepsPerStep; ++i) {
    world_.Substep(fwd, steering_target);
    // racecarGymEnv.step checks the counter before counting the step.
    counter_passed = physics_steps_ > kUpstreamPhysicsLimit;
    if (episode_ == RaceCarEpisode::kUpstream && counter_passed) break;
    ++physics_steps_;
  }
  ++steps_;
  StepResult result;
  result.reward = -world_.ChassisBallDistance();
  result.truncated = episode_ == RaceCarEpisode::kUpstream
                         ? counter_passed
                         : steps_ >= time_limit_;
  done_ = result.truncated;
  return result;
}

void RaceCar::Observe(absl::Span<double> out) const {
  const btVector3 ball = world_.BallInCarFrame();
  out[0] = static_cast<float>(ball.x());
  out[1] = static_cast<float>(ball.y());
}

Snapshot RaceCar::Save() const {
  std::vector<double> values;
  values.reserve(kSnapshotSize);
  world_.Save(&values);
  values.push_back(steps_);
  values.push_back(physics_steps_);
  values.push_back(done_ ? 1.0 : 0.0);
  return Snapshot(owner_, std::move(values));
}

absl::Status RaceCar::Restore(const Snapshot& snapshot) {
  if (snapshot.owner() != owner_) {
    return absl::InvalidArgumentError(
        "racecar: snapshot comes from another environment or other options");
  }
  const std::vector<double>& values = snapshot.values();
  if (values.size() != kSnapshotSize) {
    return absl::InvalidArgumentError(
        absl::StrCat("racecar: malformed snapshot (", values.size(),
                     " values, expected ", kSnapshotSize, ")"));
  }
  for (double value : values) {
    if (!std::isfinite(value)) {
      return absl::InvalidArgumentError(
          "racecar: malformed snapshot (non-finite value)");
    }
  }
  const double* counters = values.data() + RaceCarWorld::kStateSize;
  if (!IsCount(counters[0], time_limit_) ||
      !IsCount(counters[1], double{kPhysicsStepsPerStep} * time_limit_) ||
      (counters[2] != 0.0 && counters[2] != 1.0)) {
    return absl::InvalidArgumentError(
        "racecar: malformed snapshot (bad step counters)");
  }
  world_.Load(absl::MakeConstSpan(values).first(RaceCarWorld::kStateSize));
  steps_ = static_cast<int>(counters[0]);
  physics_steps_ = static_cast<int>(counters[1]);
  done_ = counters[2] != 0.0;
  return absl::OkStatus();
}

std::vector<NamedValue> RaceCar::Diagnostics() const {
  const CarPose pose = world_.Pose();
  const btVector3 ball = world_.BallPosition();
  return {{"x", pose.x},
          {"y", pose.y},
          {"yaw", pose.yaw},
          {"ball_x", ball.x()},
          {"ball_y", ball.y()}};
}

absl::StatusOr<std::unique_ptr<Environment>> MakeRaceCar(
    const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(const RaceCarOptions options, OptionsFrom(config));
  return std::make_unique<RaceCar>(options);
}

absl::StatusOr<EnvSpec> DescribeRaceCar(const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(const RaceCarOptions options, OptionsFrom(config));
  // The ball starts at most kMaxBallDistance away and the gap grows by at
  // most kMaxGapGrowthPerStep a step, which bounds the ball's coordinates in
  // the car's frame and the distance the reward is minus of.
  const int time_limit = TimeLimit(options);
  const double gap = kMaxBallDistance + kMaxGapGrowthPerStep * time_limit;
  return EnvSpec{.observation_size = RaceCar::kObservationSize,
                 .num_actions = RaceCar::kNumActions,
                 .max_episode_steps = time_limit,
                 .observation_bounds = {{-gap, gap}, {-gap, gap}},
                 .reward = {-gap, kMaxPenetration}};
}

}  // namespace ponder
