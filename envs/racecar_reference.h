// Compares the racecar with PyBullet's original on the reference sequences
// (../shared/reference/racecar_pybullet_trajectories.json), for the parity
// test and for recalibrating RaceCarParams (bench/racecar_fit).
//
//   PONDER_ASSIGN_OR_RETURN(std::vector<RaceCarSequence> sequences,
//                           ReadRaceCarReference(path));
//   RaceCar env(RaceCarOptions{.episode = RaceCarEpisode::kUpstream});
//   PONDER_ASSIGN_OR_RETURN(RaceCarErrors errors,
//                           CompareWithReference(sequences[0], &env));
#ifndef PONDER_ENVS_RACECAR_REFERENCE_H_
#define PONDER_ENVS_RACECAR_REFERENCE_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "envs/environment.h"

namespace ponder {

// One recorded step: the action and what the original showed after it.
struct RaceCarReferenceStep {
  int action = 0;
  double x = 0.0;  // car base (centre of mass), world frame
  double y = 0.0;
  double yaw = 0.0;
  double reward = 0.0;
};

struct RaceCarSequence {
  std::string name;
  double ball_x = 0.0;  // the ball after the reset, world frame
  double ball_y = 0.0;
  std::vector<RaceCarReferenceStep> steps;  // without the reset record
};

// Reads the reference file; an error names the file and what is missing.
absl::StatusOr<std::vector<RaceCarSequence>> ReadRaceCarReference(
    const std::string& path);

// Mean absolute errors over one sequence's steps.
struct RaceCarErrors {
  double position = 0.0;  // m, car base in the ground plane
  double heading = 0.0;   // rad, yaw difference wrapped to [-pi, pi]
  double reward = 0.0;
};

// Starts `env` (a racecar with the upstream episode rule) from the
// sequence's ball position, replays its actions and measures the errors.
// Fails if a step fails or the episode ends early or late.
absl::StatusOr<RaceCarErrors> CompareWithReference(
    const RaceCarSequence& sequence, Environment* env);

}  // namespace ponder

#endif  // PONDER_ENVS_RACECAR_REFERENCE_H_
