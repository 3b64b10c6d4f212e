// Every setting of one experiment, as plain values.
//
// Shared by `ponder run`, `ponder sweep`, the learner and the actors; above
// the modules whose settings it gathers (envs/, planning/). Each
// field is one row of the table in settings/experiment_settings.h, which gives
// its flag, its text (ToFlagArgs() hands a configuration to a child process)
// and its value in config.json. Validate() checks ranges and names the flag
// at fault. AgreedSettings() lists, in table order, what an actor and its
// learner must agree on (the learner refuses an actor whose SettingsHash()
// differs and names the first differing setting with FirstDifference()),
// among them the content hash of a plugin's library (ResolveEnvFileHash).
//
//   ExperimentConfig config;
//   config.env = {"cartpole", {}};
//   config.n_mcts = 8;
//   PONDER_RETURN_IF_ERROR(config.Validate());
//   uint64_t hash = config.SettingsHash();
#ifndef PONDER_SETTINGS_EXPERIMENT_CONFIG_H_
#define PONDER_SETTINGS_EXPERIMENT_CONFIG_H_

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "budget/budget_kind.h"
#include "common/env_config.h"
#include "planning/planning_options.h"

namespace ponder {

enum class Schedule { kSync, kAsync };
const char* ScheduleName(Schedule schedule);
// "sync" or "async"; InvalidArgument naming the text otherwise.
absl::StatusOr<Schedule> ParseSchedule(absl::string_view name);
// Flag syntax (absl/flags/marshalling.h): sync or async; for the optional
// schedule of --schedule also auto, or empty, which leave it unset.
bool AbslParseFlag(absl::string_view text, Schedule* schedule,
                   std::string* error);
std::string AbslUnparseFlag(Schedule schedule);
bool AbslParseFlag(absl::string_view text, std::optional<Schedule>* schedule,
                   std::string* error);
std::string AbslUnparseFlag(const std::optional<Schedule>& schedule);

// The value target of a step: the search's root value V_hat (the paper's),
// or the undiscounted return the episode really got from that step on
// (Monte Carlo).
enum class ValueTarget { kSearch, kReturn };
const char* ValueTargetName(ValueTarget target);  // "search" or "return"
bool AbslParseFlag(absl::string_view text, ValueTarget* target,
                   std::string* error);
std::string AbslUnparseFlag(ValueTarget target);

// One named setting as text, e.g. {"n_mcts", "8"}.
using Setting = std::pair<std::string, std::string>;

struct ExperimentConfig {
  // --env, --time_limit, --reward, --episode, --env_options
  EnvConfig env{"cartpole", {}};
  // --env_file_hash: the content hash of the file the environment is loaded
  // from (a plugin's library; envs/registry.h EnvironmentFileHash), empty
  // for a built-in one. ResolveEnvFileHash fills it in.
  std::string env_file_hash;
  uint64_t seed = 1;  // --seed
  // --n_mcts: traces per real step, >= 1; the target mean of an adaptive
  // planning rule.
  int n_mcts = 8;
  PlanningOptions planning;      // --planning and its rules' options
  double budget_seconds = 60.0;  // --budget, > 0
  BudgetKind budget_kind = BudgetKind::kWall;  // --budget_kind
  // --cost_profile: a built-in profile's name or a profile file, for
  // modeled budgets (budget/cost_profile.h); unused by the other kinds.
  std::string cost_profile = "paper2019";
  // --schedule; unset means sync with one actor and async with more.
  std::optional<Schedule> schedule;
  int actors = 1;  // --actors: actors the budget waits for, >= 1

  // Network (the paper's): --hidden_units, --hidden_layers.
  int hidden_units = 256;
  int hidden_layers = 2;
  // Trainer (the paper's): --learning_rate, --adam_epsilon,
  // --max_global_norm, --batch_size, --replay_capacity.
  double learning_rate = 1e-3;
  double adam_epsilon = 1e-5;
  double max_global_norm = 2.0;
  int batch_size = 16;
  int replay_capacity = 5000;

  // Exploration constant c: linear from c_start to c_end over c_decay_steps
  // real steps (--c_start, --c_end, --c_decay_steps; the flags default to
  // the paper's schedule for the environment, experiment/paper_defaults.h).
  double c_start = 0.8;
  double c_end = 0.05;
  int64_t c_decay_steps = 500;
  bool argmax_actions = false;  // --argmax_actions: act greedily on pi
  ValueTarget value_target = ValueTarget::kSearch;  // --value_target

  // Async schedule: training updates per new sample (0: the ratio the sync
  // schedule produces with a full buffer and full-length episodes), a new
  // weights version every publish_every updates, and samples planned with
  // weights more than max_weights_lag versions old are dropped.
  double updates_per_sample = 0.0;  // --updates_per_sample, >= 0
  int publish_every = 100;          // --publish_every, >= 1
  int max_weights_lag = 20;         // --max_weights_lag, >= 0

  // Seconds of budget between intermediate checkpoints; 0 means 10% of the
  // budget (--checkpoint_every).
  double checkpoint_every_seconds = 0.0;

  // Range checks; the error names the flag.
  absl::Status Validate() const;

  bool operator==(const ExperimentConfig&) const = default;

  // The schedule in force: `schedule` if set, else by the number of actors.
  Schedule ResolvedSchedule() const;
  // checkpoint_every_seconds, or 10% of the budget when it is 0.
  double ResolvedCheckpointEvery() const;
  // updates_per_sample, or the sync ratio (replay_capacity + T) /
  // (batch_size * T) for episodes of `episode_steps` T when it is 0.
  double ResolvedUpdatesPerSample(int episode_steps) const;

  // What actor and learner must agree on, in a fixed order. A setting whose
  // text is empty (env_file_hash of a built-in environment) is left out: a
  // new setting that is empty by default keeps existing hashes.
  std::vector<Setting> AgreedSettings() const;
  // HashSettings(AgreedSettings()).
  uint64_t SettingsHash() const;
};

// Sets config->env_file_hash to the hash of the file the environment is
// loaded from, or, when it is already set (given as a flag, or recorded by
// the run or sweep being continued), checks that the file still has it: a
// rebuilt plugin is refused naming --env_file_hash and both hashes.
absl::Status ResolveEnvFileHash(ExperimentConfig* config);

// Checksum64 (common/checksum.h) over the settings' names and values, in
// order.
uint64_t HashSettings(const std::vector<Setting>& settings);

struct SettingDifference {
  std::string name;
  std::string mine;    // empty if absent
  std::string theirs;  // empty if absent
};

// The first setting of `mine` whose value differs in `theirs` or that
// `theirs` lacks, else the first one `theirs` has and `mine` lacks; nullopt
// if they agree. `theirs` may be in another order.
std::optional<SettingDifference> FirstDifference(
    const std::vector<Setting>& mine, const std::vector<Setting>& theirs);

}  // namespace ponder

#endif  // PONDER_SETTINGS_EXPERIMENT_CONFIG_H_
