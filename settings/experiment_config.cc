#include "settings/experiment_config.h"

#include <map>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/checksum.h"
#include "common/status_macros.h"
#include "envs/registry.h"
#include "planning/planning_rules.h"
#include "settings/experiment_settings.h"

namespace ponder {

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

bool AbslParseFlag(absl::string_view text, Schedule* schedule,
                   std::string* error) {
  absl::StatusOr<Schedule> parsed = ParseSchedule(text);
  if (!parsed.ok()) {
    *error = std::string(parsed.status().message());
    return false;
  }
  *schedule = *parsed;
  return true;
}

std::string AbslUnparseFlag(Schedule schedule) {
  return ScheduleName(schedule);
}

bool AbslParseFlag(absl::string_view text, std::optional<Schedule>* schedule,
                   std::string* error) {
  if (text.empty() || text == "auto") {
    schedule->reset();
    return true;
  }
  Schedule parsed;
  if (!AbslParseFlag(text, &parsed, error)) return false;
  *schedule = parsed;
  return true;
}

std::string AbslUnparseFlag(const std::optional<Schedule>& schedule) {
  return schedule.has_value() ? ScheduleName(*schedule) : "auto";
}

const char* ValueTargetName(ValueTarget target) {
  return target == ValueTarget::kSearch ? "search" : "return";
}

bool AbslParseFlag(absl::string_view text, ValueTarget* target,
                   std::string* error) {
  for (ValueTarget known : {ValueTarget::kSearch, ValueTarget::kReturn}) {
    if (text == ValueTargetName(known)) {
      *target = known;
      return true;
    }
  }
  *error = absl::StrCat("unknown value target '", text, "' (search or return)");
  return false;
}

std::string AbslUnparseFlag(ValueTarget target) {
  return ValueTargetName(target);
}

absl::Status ExperimentConfig::Validate() const {
  // Each setting's own range, then what settings require of each other.
  for (const ExperimentSetting& setting : ExperimentSettings()) {
    PONDER_RETURN_IF_ERROR(setting.check(*this));
  }
  if (IsPriced(budget_kind) && cost_profile.empty()) {
    return absl::InvalidArgumentError(
        "--cost_profile must name a profile or file for a modeled budget");
  }
  PONDER_RETURN_IF_ERROR(CheckRulesTogether(planning));
  if (replay_capacity < batch_size) {
    return absl::InvalidArgumentError(
        absl::StrCat("--replay_capacity (", replay_capacity,
                     ") must be >= --batch_size (", batch_size, ")"));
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

std::vector<Setting> ExperimentConfig::AgreedSettings() const {
  std::vector<Setting> agreed;
  for (const ExperimentSetting& setting : ExperimentSettings()) {
    if (!setting.agreed_text) continue;
    std::string text = setting.agreed_text(*this);
    if (!text.empty()) agreed.push_back({setting.name, std::move(text)});
  }
  return agreed;
}

uint64_t ExperimentConfig::SettingsHash() const {
  return HashSettings(AgreedSettings());
}

absl::Status ResolveEnvFileHash(ExperimentConfig* config) {
  PONDER_ASSIGN_OR_RETURN(const std::string hash,
                          EnvironmentFileHash(config->env));
  if (config->env_file_hash.empty()) {
    config->env_file_hash = hash;
    return absl::OkStatus();
  }
  if (config->env_file_hash == hash) return absl::OkStatus();
  return absl::InvalidArgumentError(
      hash.empty()
          ? absl::StrCat("--env_file_hash=", config->env_file_hash,
                         " but --env=", config->env.name,
                         " is built in, loaded from no file")
          : absl::StrCat("--env_file_hash=", config->env_file_hash,
                         " but the library of --env=", config->env.name,
                         " has hash ", hash,
                         ": it was rebuilt or replaced since the run's "
                         "settings were made"));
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
