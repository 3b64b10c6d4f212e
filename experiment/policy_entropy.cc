#include "experiment/policy_entropy.h"

#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/status_macros.h"
#include "net/checkpoint.h"
#include "net/network.h"

namespace ponder {

absl::StatusOr<EntropyGrid> ComputeEntropyGrid(
    const std::string& checkpoint_path, const EntropyGridOptions& options) {
  if (options.points < 2 || !(options.half_width > 0)) {
    return absl::InvalidArgumentError(
        "entropy grid: needs at least 2 points and a positive half width");
  }
  PONDER_ASSIGN_OR_RETURN(Checkpoint checkpoint,
                          ReadCheckpoint(checkpoint_path));
  const int observation_size = checkpoint.shape.observation_size;
  if (observation_size < 2) {
    return absl::InvalidArgumentError(
        absl::StrCat(checkpoint_path, ": the network's observation has ",
                     observation_size, " entries; the entropy grid needs two"));
  }
  PONDER_ASSIGN_OR_RETURN(PolicyValueNetwork network,
                          PolicyValueNetwork::Create(checkpoint.shape, 0));
  absl::Status loaded = network.SetParameters(checkpoint.parameters);
  if (!loaded.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(checkpoint_path, ": ", loaded.message()));
  }

  EntropyGrid grid;
  grid.num_actions = network.num_actions();
  const int n = options.points;
  for (int i = 0; i < n; ++i) {
    const double coordinate =
        -options.half_width + 2.0 * options.half_width * i / (n - 1);
    grid.xs.push_back(coordinate);
    grid.ys.push_back(coordinate);
  }
  // One batch per grid row keeps the forward passes few and small.
  std::vector<float> observations(n * observation_size, 0.0f);
  std::vector<float> priors(n * grid.num_actions);
  std::vector<float> values(n);
  for (double y : grid.ys) {
    for (int i = 0; i < n; ++i) {
      observations[i * observation_size] = static_cast<float>(grid.xs[i]);
      observations[i * observation_size + 1] = static_cast<float>(y);
    }
    network.Evaluate(observations, n, absl::MakeSpan(priors),
                     absl::MakeSpan(values));
    for (int i = 0; i < n; ++i) {
      double entropy = 0.0;
      for (int a = 0; a < grid.num_actions; ++a) {
        const double p = priors[i * grid.num_actions + a];
        if (p > 0) entropy -= p * std::log(p);
      }
      grid.entropy.push_back(entropy);
    }
  }
  return grid;
}

std::string EntropyGridCsv(const EntropyGrid& grid) {
  std::string text = "x,y,entropy\n";
  for (size_t row = 0; row < grid.ys.size(); ++row) {
    for (size_t column = 0; column < grid.xs.size(); ++column) {
      absl::StrAppend(
          &text,
          absl::StrFormat("%.6g,%.6g,%.6g\n", grid.xs[column], grid.ys[row],
                          grid.entropy[row * grid.xs.size() + column]));
    }
  }
  return text;
}

}  // namespace ponder
