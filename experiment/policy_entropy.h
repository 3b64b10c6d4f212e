// The policy network's entropy over a grid of observations, for the paper's
// RaceCar figure: how sure the policy is about where to drive for each ball
// position (x forward, y left, in the car's frame).
//
//   PONDER_ASSIGN_OR_RETURN(
//       EntropyGrid grid,
//       ComputeEntropyGrid("runs/n32-s1/checkpoints/t1620.bin", {}));
//   PONDER_RETURN_IF_ERROR(WriteFileAtomically(path, EntropyGridCsv(grid)));
//
// The grid spans the first two observation entries; any further entries are
// held at 0.
#ifndef PONDER_EXPERIMENT_POLICY_ENTROPY_H_
#define PONDER_EXPERIMENT_POLICY_ENTROPY_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace ponder {

struct EntropyGridOptions {
  // The grid covers [-half_width, half_width] on both axes (metres for
  // RaceCar: the ball starts 5-7 m from the car).
  double half_width = 8.0;
  int points = 65;  // per axis, >= 2
};

struct EntropyGrid {
  std::vector<double> xs;       // ascending, points values
  std::vector<double> ys;       // ascending, points values
  std::vector<double> entropy;  // nats; ys.size() rows of xs.size()
  int num_actions = 0;          // the maximum entropy is ln(num_actions)
};

// Loads the checkpoint (net/checkpoint.h) and evaluates its policy at every
// grid point. Errors name the checkpoint; a network whose observation has
// fewer than two entries is InvalidArgument.
absl::StatusOr<EntropyGrid> ComputeEntropyGrid(
    const std::string& checkpoint_path, const EntropyGridOptions& options);

// "x,y,entropy" rows.
std::string EntropyGridCsv(const EntropyGrid& grid);

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_POLICY_ENTROPY_H_
