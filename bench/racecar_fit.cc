// Recalibration aid for the racecar: replays the eight PyBullet reference
// sequences with the car's parameters overridden and prints the mean errors
// the parity test bounds (0.15 each).
//
//   racecar_fit                                   # the committed defaults
//   racecar_fit drive_gain=18 cornering_speed_loss=0.1
//
// Parameter names are RaceCarParams' fields (envs/racecar_world.h).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "envs/racecar.h"
#include "envs/racecar_reference.h"

namespace ponder {
namespace {

struct Param {
  const char* name;
  double RaceCarParams::*field;
};

constexpr Param kParams[] = {
    {"top_speed", &RaceCarParams::top_speed},
    {"drive_gain", &RaceCarParams::drive_gain},
    {"front_drive_share", &RaceCarParams::front_drive_share},
    {"brake_gain", &RaceCarParams::brake_gain},
    {"cornering_speed_loss", &RaceCarParams::cornering_speed_loss},
    {"steering_lag", &RaceCarParams::steering_lag},
    {"suspension_stiffness", &RaceCarParams::suspension_stiffness},
    {"suspension_damping", &RaceCarParams::suspension_damping},
    {"front_friction_slip", &RaceCarParams::front_friction_slip},
    {"rear_friction_slip", &RaceCarParams::rear_friction_slip},
    {"roll_influence", &RaceCarParams::roll_influence},
};

// Applies one "name=value" argument; false (with a message) if it is not one.
bool Override(const std::string& arg, RaceCarParams* params) {
  const size_t eq = arg.find('=');
  char* end = nullptr;
  const double value =
      eq == std::string::npos ? 0.0 : std::strtod(arg.c_str() + eq + 1, &end);
  for (const Param& param : kParams) {
    if (arg.compare(0, eq, param.name) != 0) continue;
    if (end == nullptr || end == arg.c_str() + eq + 1 || *end != '\0') break;
    params->*param.field = value;
    return true;
  }
  std::fprintf(stderr, "racecar_fit: '%s' is not name=number with name one of:",
               arg.c_str());
  for (const Param& param : kParams) std::fprintf(stderr, " %s", param.name);
  std::fprintf(stderr, "\n");
  return false;
}

int Run(int argc, char** argv) {
  RaceCarOptions options;
  options.episode = RaceCarEpisode::kUpstream;
  for (int i = 1; i < argc; ++i) {
    if (!Override(argv[i], &options.car)) return 2;
  }
  absl::StatusOr<std::vector<RaceCarSequence>> sequences =
      ReadRaceCarReference(std::string(PONDER_SHARED_DIR) +
                           "/reference/racecar_pybullet_trajectories.json");
  if (!sequences.ok()) {
    std::fprintf(stderr, "racecar_fit: %s\n",
                 std::string(sequences.status().message()).c_str());
    return 1;
  }
  RaceCar env(options);
  double worst = 0.0;
  std::printf("%-16s %10s %12s %10s\n", "sequence", "position_m", "heading_rad",
              "reward");
  for (const RaceCarSequence& sequence : *sequences) {
    absl::StatusOr<RaceCarErrors> errors = CompareWithReference(sequence, &env);
    if (!errors.ok()) {
      std::fprintf(stderr, "racecar_fit: %s\n",
                   std::string(errors.status().message()).c_str());
      return 1;
    }
    std::printf("%-16s %10.4f %12.4f %10.4f\n", sequence.name.c_str(),
                errors->position, errors->heading, errors->reward);
    worst =
        std::max({worst, errors->position, errors->heading, errors->reward});
  }
  std::printf("worst %.4f (tolerance 0.15)\n", worst);
  return 0;
}

}  // namespace
}  // namespace ponder

int main(int argc, char** argv) { return ponder::Run(argc, argv); }
