#include "common/experiment_config.h"

#include <cmath>
#include <map>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/checksum.h"
#include "common/shortest_decimal.h"

namespace ponder {
namespace {

absl::Status Refuse(absl::string_view flag, absl::string_view requirement,
                    absl::string_view value) {
  return absl::InvalidArgumentError(
      absl::StrCat("--", flag, " must be ", requirement, " (got ", value, ")"));
}

}  // namespace

const char* ScheduleName(Schedule schedule) {
  return schedule == Schedule::kSync ? "sync" : "async";
}

absl::StatusOr<Schedule> ParseSchedule(absl::string_view name) {
  for (Schedule schedule : {Schedule::kSync, Schedule::kAsync}) {
    if (name == ScheduleName(schedule)) return schedule;
  }
  return absl::InvalidArgumentError(
      absl::StrCat("unknown schedule '", name, "' (sync or async)"));
}

absl::Status ExperimentConfig::Validate() const {
  if (env.name.empty()) return Refuse("env", "an environment name", "''");
  if (n_mcts < 1) return Refuse("n_mcts", ">= 1", absl::StrCat(n_mcts));
  if (!(budget_seconds > 0.0) || !std::isfinite(budget_seconds)) {
    return Refuse("budget", "a positive duration",
                  ShortestDecimal(budget_seconds));
  }
  if (budget_kind == BudgetKind::kModeled && cost_profile.empty()) {
    return Refuse("cost_profile", "a profile name or file", "''");
  }
  if (actors < 1) return Refuse("actors", ">= 1", absl::StrCat(actors));
  if (hidden_units < 1 || hidden_layers < 1) {
    return Refuse("hidden_units", "network sizes >= 1",
                  absl::StrCat(hidden_units, "x", hidden_layers));
  }
  if (!(learning_rate > 0.0) || !(adam_epsilon > 0.0) ||
      !(max_global_norm > 0.0)) {
    return absl::InvalidArgumentError(
        "trainer options (learning rate, epsilon, clip norm) must be > 0");
  }
  if (batch_size < 1 || replay_capacity < batch_size) {
    return absl::InvalidArgumentError(
        absl::StrCat("replay capacity (", replay_capacity,
                     ") must be >= batch size (", batch_size, ") >= 1"));
  }
  if (!std::isfinite(c_start) || c_start < 0.0) {
    return Refuse("c_start", "finite and >= 0", ShortestDecimal(c_start));
  }
  if (!std::isfinite(c_end) || c_end < 0.0) {
    return Refuse("c_end", "finite and >= 0", ShortestDecimal(c_end));
  }
  if (c_decay_steps < 0) {
    return Refuse("c_decay_steps", ">= 0", absl::StrCat(c_decay_steps));
  }
  if (!std::isfinite(updates_per_sample) || updates_per_sample < 0.0) {
    return Refuse("updates_per_sample", "finite and >= 0 (0: automatic)",
                  ShortestDecimal(updates_per_sample));
  }
  if (publish_every < 1) {
    return Refuse("publish_every", ">= 1", absl::StrCat(publish_every));
  }
  if (max_weights_lag < 0) {
    return Refuse("max_weights_lag", ">= 0", absl::StrCat(max_weights_lag));
  }
  if (!std::isfinite(checkpoint_every_seconds) ||
      checkpoint_every_seconds < 0.0) {
    return Refuse("checkpoint_every", "a duration >= 0 (0: 10% of budget)",
                  ShortestDecimal(checkpoint_every_seconds));
  }
  return absl::OkStatus();
}

Schedule ExperimentConfig::ResolvedSchedule() const {
  if (schedule.has_value()) return *schedule;
  return actors == 1 ? Schedule::kSync : Schedule::kAsync;
}

double ExperimentConfig::ResolvedCheckpointEvery() const {
  return checkpoint_every_seconds > 0.0 ? checkpoint_every_seconds
                                        : 0.1 * budget_seconds;
}

double ExperimentConfig::ResolvedUpdatesPerSample(int episode_steps) const {
  if (updates_per_sample > 0.0 || episode_steps < 1) return updates_per_sample;
  // Sync: one pass over the full buffer plus one over the episode, per
  // episode of T new samples.
  return static_cast<double>(replay_capacity + episode_steps) /
         (static_cast<double>(batch_size) * episode_steps);
}

Json ExperimentConfig::ToJson() const {
  return {
      {"env", env.name},
      {"env_options", env.options},
      {"seed", seed},
      {"n_mcts", n_mcts},
      {"budget_s", budget_seconds},
      {"budget_kind", BudgetKindName(budget_kind)},
      {"cost_profile",
       budget_kind == BudgetKind::kModeled ? Json(cost_profile) : Json()},
      {"schedule", ScheduleName(ResolvedSchedule())},
      {"actors", actors},
      {"hidden_units", hidden_units},
      {"hidden_layers", hidden_layers},
      {"learning_rate", learning_rate},
      {"adam_epsilon", adam_epsilon},
      {"max_global_norm", max_global_norm},
      {"batch_size", batch_size},
      {"replay_capacity", replay_capacity},
      {"c_start", c_start},
      {"c_end", c_end},
      {"c_decay_steps", c_decay_steps},
      {"argmax_actions", argmax_actions},
      {"value_target", return_value_targets ? "return" : "search"},
      {"updates_per_sample", updates_per_sample},
      {"publish_every", publish_every},
      {"max_weights_lag", max_weights_lag},
      {"checkpoint_every_s", ResolvedCheckpointEvery()},
  };
}

std::vector<Setting> ExperimentConfig::AgreedSettings() const {
  return {
      {"env", env.Canonical()},
      {"seed", absl::StrCat(seed)},
      {"n_mcts", absl::StrCat(n_mcts)},
      {"hidden_units", absl::StrCat(hidden_units)},
      {"hidden_layers", absl::StrCat(hidden_layers)},
      {"c_start", ShortestDecimal(c_start)},
      {"c_end", ShortestDecimal(c_end)},
      {"c_decay_steps", absl::StrCat(c_decay_steps)},
      {"argmax_actions", argmax_actions ? "true" : "false"},
      {"value_target", return_value_targets ? "return" : "search"},
  };
}

uint64_t ExperimentConfig::SettingsHash() const {
  return HashSettings(AgreedSettings());
}

uint64_t HashSettings(const std::vector<Setting>& settings) {
  std::string text;
  for (const auto& [name, value] : settings) {
    // A terminating zero after each field keeps "ab","c" apart from "a","bc".
    absl::StrAppend(&text, name, absl::string_view("\0", 1), value,
                    absl::string_view("\0", 1));
  }
  return Checksum64(text);
}

std::optional<SettingDifference> FirstDifference(
    const std::vector<Setting>& mine, const std::vector<Setting>& theirs) {
  const std::map<std::string, std::string> theirs_by_name(theirs.begin(),
                                                          theirs.end());
  for (const auto& [name, value] : mine) {
    auto it = theirs_by_name.find(name);
    if (it == theirs_by_name.end()) return SettingDifference{name, value, ""};
    if (it->second != value) {
      return SettingDifference{name, value, it->second};
    }
  }
  const std::map<std::string, std::string> mine_by_name(mine.begin(),
                                                        mine.end());
  for (const auto& [name, value] : theirs) {
    if (!mine_by_name.contains(name)) {
      return SettingDifference{name, "", value};
    }
  }
  return std::nullopt;
}

}  // namespace ponder
