#include "cli/experiment_flags.h"

#include <cstdint>
#include <string>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "cli/env_flags.h"
#include "cli/subcommand.h"
#include "common/status_macros.h"
#include "costs/cost_profile.h"
#include "envs/registry.h"
#include "experiment/paper_defaults.h"

ABSL_FLAG(std::string, n_mcts, "8",
          "Search traces per real step (one integer >= 1; `ponder sweep` "
          "takes a comma-separated list).");
ABSL_FLAG(std::string, budget, "60s",
          "The run's global time budget, a duration such as 60s, 500s, 2m.");
ABSL_FLAG(std::string, budget_kind, "wall",
          "wall: seconds on the learner's clock; cpu: CPU seconds of all "
          "processes together; modeled: what every operation costs under "
          "--cost_profile, summed over all processes (the same on every "
          "machine).");
ABSL_FLAG(std::string, cost_profile, "paper2019",
          "For --budget_kind=modeled: a built-in cost profile (paper2019: the "
          "original implementation's costs; native: this build's, measured by "
          "`ponder calibrate`; flops: network FLOPs plus a stated cost per "
          "environment step) or the path of a profile file.");
ABSL_FLAG(std::string, schedule, "auto",
          "sync (the paper's: an actor waits for the training pass after each "
          "episode), async (actors never wait) or auto (sync with one actor, "
          "async with more).");
ABSL_FLAG(int, actors, 1,
          "Actors the learner waits for before the budget "
          "starts.");
ABSL_FLAG(std::string, c_start, "",
          "Exploration constant at step 0 (default: the paper's for the env).");
ABSL_FLAG(std::string, c_end, "",
          "Exploration constant after the decay (default: the paper's).");
ABSL_FLAG(std::string, c_decay_steps, "",
          "Real steps over which c decays linearly (default: the paper's).");
ABSL_FLAG(bool, argmax_actions, false,
          "Act on the most visited root action instead of sampling from pi.");
ABSL_FLAG(std::string, value_target, "search",
          "search: a step's value target is the search's root value (the "
          "paper's); return: the undiscounted return the episode got from "
          "that step on.");
ABSL_FLAG(double, updates_per_sample, 0.0,
          "Async: training updates per new sample (0: the ratio of the sync "
          "schedule with a full buffer).");
ABSL_FLAG(int, publish_every, 100,
          "Async: publish new weights every this many updates.");
ABSL_FLAG(int, max_weights_lag, 20,
          "Async: drop samples planned with weights more than this many "
          "versions old.");
ABSL_FLAG(std::string, checkpoint_every, "",
          "Budget time between intermediate checkpoints, a duration (default: "
          "10% of the budget).");

namespace ponder::cli {
namespace {

absl::Status BadFlag(absl::string_view flag, absl::string_view requirement,
                     absl::string_view value) {
  return absl::InvalidArgumentError(absl::StrCat(
      "--", flag, " must be ", requirement, " (got '", value, "')"));
}

absl::StatusOr<double> ParseSeconds(absl::string_view flag,
                                    const std::string& text) {
  absl::Duration duration;
  if (!absl::ParseDuration(text, &duration)) {
    return BadFlag(flag, "a duration such as 60s, 500s or 2m", text);
  }
  return absl::ToDoubleSeconds(duration);
}

// Overrides `*value` when the flag text is not empty.
absl::Status OptionalDouble(absl::string_view flag, const std::string& text,
                            double* value) {
  if (text.empty()) return absl::OkStatus();
  if (!absl::SimpleAtod(text, value)) return BadFlag(flag, "a number", text);
  return absl::OkStatus();
}

}  // namespace

const std::vector<std::string_view>& ExperimentFlagNames() {
  static const auto* names = [] {
    auto* out = new std::vector<std::string_view>(std::begin(kEnvFlags),
                                                  std::end(kEnvFlags));
    for (std::string_view name :
         {"seed", "n_mcts", "budget", "budget_kind", "cost_profile", "schedule",
          "actors", "c_start", "c_end", "c_decay_steps", "argmax_actions",
          "value_target", "updates_per_sample", "publish_every",
          "max_weights_lag", "checkpoint_every"}) {
      out->push_back(name);
    }
    return out;
  }();
  return *names;
}

std::vector<std::string_view> ExperimentFlagNames(
    std::initializer_list<std::string_view> extra) {
  std::vector<std::string_view> names = ExperimentFlagNames();
  names.insert(names.end(), extra.begin(), extra.end());
  return names;
}

std::string NMctsFlagText() { return absl::GetFlag(FLAGS_n_mcts); }

absl::StatusOr<ExperimentConfig> ExperimentConfigFromFlags() {
  ExperimentConfig config;
  PONDER_ASSIGN_OR_RETURN(config.env, EnvConfigFromFlags());
  // Refuse an unknown environment or option before anything starts.
  if (absl::Status known = DescribeEnvironment(config.env).status();
      !known.ok()) {
    return absl::Status(
        known.code(),
        absl::StrCat("--env=", config.env.Canonical(), ": ", known.message()));
  }
  config.seed = absl::GetFlag(FLAGS_seed);

  const std::string n_mcts = absl::GetFlag(FLAGS_n_mcts);
  if (!absl::SimpleAtoi(n_mcts, &config.n_mcts) || config.n_mcts < 1) {
    return BadFlag("n_mcts", "one integer >= 1", n_mcts);
  }
  PONDER_ASSIGN_OR_RETURN(config.budget_seconds,
                          ParseSeconds("budget", absl::GetFlag(FLAGS_budget)));
  PONDER_ASSIGN_OR_RETURN(config.budget_kind,
                          ParseBudgetKind(absl::GetFlag(FLAGS_budget_kind)));
  config.cost_profile = absl::GetFlag(FLAGS_cost_profile);
  if (config.budget_kind == BudgetKind::kModeled) {
    // A bad profile is refused before any process starts.
    PONDER_RETURN_IF_ERROR(CostProfile::Load(config.cost_profile).status());
  }
  const std::string schedule = absl::GetFlag(FLAGS_schedule);
  if (schedule == "sync") {
    config.schedule = Schedule::kSync;
  } else if (schedule == "async") {
    config.schedule = Schedule::kAsync;
  } else if (schedule != "auto" && !schedule.empty()) {
    return BadFlag("schedule", "sync, async or auto", schedule);
  }
  config.actors = absl::GetFlag(FLAGS_actors);

  PONDER_ASSIGN_OR_RETURN(ExplorationSchedule paper,
                          PaperExploration(config.env.name));
  config.c_start = paper.start;
  config.c_end = paper.end;
  config.c_decay_steps = paper.decay_steps;
  PONDER_RETURN_IF_ERROR(
      OptionalDouble("c_start", absl::GetFlag(FLAGS_c_start), &config.c_start));
  PONDER_RETURN_IF_ERROR(
      OptionalDouble("c_end", absl::GetFlag(FLAGS_c_end), &config.c_end));
  const std::string decay = absl::GetFlag(FLAGS_c_decay_steps);
  if (!decay.empty() && !absl::SimpleAtoi(decay, &config.c_decay_steps)) {
    return BadFlag("c_decay_steps", "an integer", decay);
  }
  config.argmax_actions = absl::GetFlag(FLAGS_argmax_actions);
  const std::string value_target = absl::GetFlag(FLAGS_value_target);
  if (value_target != "search" && value_target != "return") {
    return BadFlag("value_target", "search or return", value_target);
  }
  config.value_target =
      value_target == "return" ? ValueTarget::kReturn : ValueTarget::kSearch;

  config.updates_per_sample = absl::GetFlag(FLAGS_updates_per_sample);
  config.publish_every = absl::GetFlag(FLAGS_publish_every);
  config.max_weights_lag = absl::GetFlag(FLAGS_max_weights_lag);
  const std::string checkpoint_every = absl::GetFlag(FLAGS_checkpoint_every);
  if (!checkpoint_every.empty()) {
    PONDER_ASSIGN_OR_RETURN(config.checkpoint_every_seconds,
                            ParseSeconds("checkpoint_every", checkpoint_every));
  }
  PONDER_RETURN_IF_ERROR(config.Validate());
  return config;
}

}  // namespace ponder::cli
