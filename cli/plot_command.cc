// `ponder plot DIR`: the figures of a sweep directory (experiment/figures.h).
#include <cstdio>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "cli/subcommand.h"
#include "experiment/figures.h"
#include "experiment/sweep_config.h"

ABSL_FLAG(std::string, entropy_n_mcts, "",
          "RaceCar: the n_mcts values whose policy-entropy maps are drawn, "
          "comma-separated (default: all).");

namespace ponder::cli {
namespace {

int PlotMain(const std::vector<char*>& args) {
  if (args.size() != 1) {
    std::fprintf(stderr, "usage: ponder plot SWEEP_DIR\n");
    return 2;
  }
  FigureOptions options;
  if (const std::string chosen = absl::GetFlag(FLAGS_entropy_n_mcts);
      !chosen.empty()) {
    absl::StatusOr<std::vector<int>> values = ParseNmctsList(chosen);
    if (!values.ok()) {
      std::fprintf(stderr, "ponder plot: --entropy_n_mcts: %s\n",
                   std::string(values.status().message()).c_str());
      return 2;
    }
    options.entropy_n_mcts = *values;
  }
  absl::StatusOr<std::vector<std::string>> figures =
      MakeFigures(args[0], options);
  if (!figures.ok()) {
    std::fprintf(stderr, "ponder plot: %s\n",
                 std::string(figures.status().message()).c_str());
    return 1;
  }
  for (const std::string& figure : *figures)
    std::printf("%s\n", figure.c_str());
  return 0;
}

}  // namespace

extern const Subcommand kPlotCommand = {
    .name = "plot",
    .summary =
        "draw a sweep's figures (learning curves, trade-off, time, "
        "policy entropy)",
    .flags = {"entropy_n_mcts"},
    .run = PlotMain,
};

}  // namespace ponder::cli
