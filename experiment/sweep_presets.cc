#include "experiment/sweep_presets.h"

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace ponder {
namespace {

using Settings = std::map<std::string, std::string>;

// The paper's sequential loop, charged on the modeled clock of the
// original's costs, so that a preset's budget means what the paper's wall
// clock meant, on any machine.
Settings PapersLoop(Settings environment) {
  environment.insert({{"schedule", "sync"},
                      {"budget_kind", "modeled"},
                      {"cost_profile", "paper2019"}});
  return environment;
}

// Grids bracket the paper's best budgets (8, 32, 32), CartPole's finely;
// RaceCar's is the grid of the original's recorded runs plus 8 below it.
std::vector<SweepPreset> MakePresets() {
  const SweepPreset cartpole = {
      .name = "paper-cartpole",
      .budget_seconds = 500.0,
      .n_mcts = {1, 2, 4, 6, 8, 12, 16, 24, 32, 64, 128, 256},
      .seeds = 10,
      .settings = PapersLoop({{"env", "cartpole"}})};
  const SweepPreset mountaincar = {
      .name = "paper-mountaincar",
      .budget_seconds = 150.0 * 60,
      .n_mcts = {4, 8, 16, 32, 64, 128},
      .seeds = 5,
      .settings = PapersLoop({{"env", "mountaincar"}, {"reward", "paper"}})};
  // The paper's MountainCar with the two changes that make it learn
  // (docs/reproduction.md): value targets from the returns the episodes got
  // instead of the search's bootstrapped values, which diverge with
  // gamma = 1, and actions greedy on the visit counts.
  SweepPreset mountaincar_learns = mountaincar;
  mountaincar_learns.name = "mountaincar-return-greedy";
  mountaincar_learns.settings.insert(
      {{"value_target", "return"}, {"argmax_actions", "true"}});
  const SweepPreset racecar = {
      .name = "paper-racecar",
      .budget_seconds = 270.0 * 60,
      .n_mcts = {8, 16, 32, 64, 128},
      .seeds = 5,
      .settings = PapersLoop({{"env", "racecar"}, {"episode", "paper"}})};
  // The paper never ran Acrobot-v1: its method and clock there, on a fine
  // grid (docs/reproduction.md). 1500 s is three CartPole budgets: an
  // Acrobot episode runs up to 500 steps, CartPole's 200.
  const SweepPreset acrobot = {
      .name = "acrobot",
      .budget_seconds = 1500.0,
      .n_mcts = {1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 64},
      .seeds = 5,
      .settings = PapersLoop({{"env", "acrobot"}})};
  return {cartpole, mountaincar, mountaincar_learns, racecar, acrobot};
}

}  // namespace

absl::StatusOr<SweepPreset> FindPreset(std::string_view name) {
  static const auto* const presets =
      new std::vector<SweepPreset>(MakePresets());
  std::vector<std::string> known;
  for (const SweepPreset& preset : *presets) {
    if (preset.name == name) return preset;
    known.push_back(preset.name);
  }
  return absl::NotFoundError(
      absl::StrCat("--preset: unknown preset '", std::string(name),
                   "' (known: ", absl::StrJoin(known, ", "), ")"));
}

}  // namespace ponder
