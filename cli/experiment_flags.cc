#include "cli/experiment_flags.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "absl/flags/flag.h"
#include "absl/flags/marshalling.h"
#include "absl/flags/reflection.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "budget/budget_meter.h"
#include "cli/flag_values.h"
#include "common/status_macros.h"
#include "envs/registry.h"
#include "experiment/paper_defaults.h"

namespace ponder::cli {
namespace {

const ExperimentSetting& RowOf(const char* name) {
  const ExperimentSetting* setting = FindExperimentSetting(name);
  if (setting == nullptr) {
    std::fprintf(
        stderr, "ponder: flag --%s has no row in ExperimentSettings()\n", name);
    std::abort();
  }
  return *setting;
}

// The default of the flag `name` of type T: its row's default text.
template <typename T>
T SettingFlagDefault(const char* name) {
  T value{};
  std::string error;
  if (!absl::ParseFlag<T>(RowOf(name).flag_default, &value, &error)) {
    std::fprintf(stderr,
                 "ponder: flag --%s: its row's default '%s' is not of the "
                 "flag's type: %s\n",
                 name, RowOf(name).flag_default.c_str(), error.c_str());
    std::abort();
  }
  return value;
}

const std::string& SettingHelp(const char* name) { return RowOf(name).help; }

}  // namespace
}  // namespace ponder::cli

// One flag per row of ExperimentSettings(), in its order, of the type whose
// syntax the row's text is; the row gives the default and the help, so
// neither can drift from ExperimentConfig. A flag that does not match its
// row stops the program at the flag's first use (every command's --help).
#define PONDER_SETTING_FLAG(Type, name)                               \
  ABSL_FLAG(Type, name, ponder::cli::SettingFlagDefault<Type>(#name), \
            ponder::cli::SettingHelp(#name))

PONDER_SETTING_FLAG(std::string, env);
PONDER_SETTING_FLAG(std::optional<int>, time_limit);
PONDER_SETTING_FLAG(std::optional<std::string>, reward);
PONDER_SETTING_FLAG(std::optional<std::string>, episode);
PONDER_SETTING_FLAG(std::optional<std::string>, env_options);
PONDER_SETTING_FLAG(std::string, env_file_hash);
PONDER_SETTING_FLAG(uint64_t, seed);
// Text: `ponder sweep` reads it as a list.
PONDER_SETTING_FLAG(std::string, n_mcts);
// Text: `ponder sweep` reads it as a list of rules.
PONDER_SETTING_FLAG(std::string, planning);
PONDER_SETTING_FLAG(int, paper_base);
PONDER_SETTING_FLAG(int, paper_min);
PONDER_SETTING_FLAG(int, paper_max);
PONDER_SETTING_FLAG(int, visit_cap_min);
PONDER_SETTING_FLAG(double, kl_threshold);
PONDER_SETTING_FLAG(double, kl_pace);
PONDER_SETTING_FLAG(double, kl_bank);
PONDER_SETTING_FLAG(double, pcr_full_probability);
PONDER_SETTING_FLAG(double, pcr_cheap_ratio);
PONDER_SETTING_FLAG(double, pcr_cheap_value_weight);
PONDER_SETTING_FLAG(int, gumbel_considered_actions);
PONDER_SETTING_FLAG(double, gumbel_c_visit);
PONDER_SETTING_FLAG(double, gumbel_c_scale);
PONDER_SETTING_FLAG(double, gumbel_spread_floor);
PONDER_SETTING_FLAG(absl::Duration, budget);
PONDER_SETTING_FLAG(ponder::BudgetKind, budget_kind);
PONDER_SETTING_FLAG(std::string, cost_profile);
PONDER_SETTING_FLAG(std::optional<ponder::Schedule>, schedule);
PONDER_SETTING_FLAG(int, actors);
PONDER_SETTING_FLAG(int, hidden_units);
PONDER_SETTING_FLAG(int, hidden_layers);
PONDER_SETTING_FLAG(double, learning_rate);
PONDER_SETTING_FLAG(double, adam_epsilon);
PONDER_SETTING_FLAG(double, max_global_norm);
PONDER_SETTING_FLAG(int, batch_size);
PONDER_SETTING_FLAG(int, replay_capacity);
PONDER_SETTING_FLAG(std::optional<double>, c_start);
PONDER_SETTING_FLAG(std::optional<double>, c_end);
PONDER_SETTING_FLAG(std::optional<int64_t>, c_decay_steps);
PONDER_SETTING_FLAG(bool, argmax_actions);
PONDER_SETTING_FLAG(ponder::ValueTarget, value_target);
PONDER_SETTING_FLAG(double, updates_per_sample);
PONDER_SETTING_FLAG(int, publish_every);
PONDER_SETTING_FLAG(int, max_weights_lag);
PONDER_SETTING_FLAG(std::optional<absl::Duration>, checkpoint_every);

namespace ponder::cli {

const std::vector<std::string_view>& ExperimentFlagNames() {
  static const auto* names = [] {
    auto* out = new std::vector<std::string_view>;
    for (const ExperimentSetting& setting : ExperimentSettings()) {
      out->push_back(setting.name);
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

SettingTexts ExperimentFlagTexts() {
  SettingTexts texts;
  for (const ExperimentSetting& setting : ExperimentSettings()) {
    // A row without a flag (a rule's new option, say) would read as empty.
    if (absl::FindCommandLineFlag(setting.name) == nullptr) {
      std::fprintf(stderr,
                   "ponder: setting --%s has no PONDER_SETTING_FLAG in "
                   "cli/experiment_flags.cc\n",
                   setting.name.c_str());
      std::abort();
    }
    texts[setting.name] = FlagValue(setting.name);
  }
  return texts;
}

absl::StatusOr<ExperimentConfig> CheckedExperimentConfig(
    const SettingTexts& texts) {
  // The environment first, as the registry names what is wrong with it:
  // the defaults of the exploration settings depend on it.
  ExperimentConfig named;
  PONDER_RETURN_IF_ERROR(ApplySettingTexts(texts, &named));
  if (named.env.name.empty()) {
    return absl::InvalidArgumentError("--env must name an environment");
  }
  if (absl::Status known = DescribeEnvironment(named.env).status();
      !known.ok()) {
    return absl::Status(
        known.code(),
        absl::StrCat("--env=", named.env.Canonical(), ": ", known.message()));
  }
  PONDER_ASSIGN_OR_RETURN(ExperimentConfig config,
                          ExperimentConfigFromTexts(texts));
  PONDER_RETURN_IF_ERROR(ResolveEnvFileHash(&config));
  PONDER_ASSIGN_OR_RETURN(
      std::optional<CostProfile> profile,
      CostProfileFor(config.budget_kind, config.cost_profile));
  if (profile.has_value()) {
    PONDER_RETURN_IF_ERROR(profile->CheckPrices(config.env.name));
  }
  return config;
}

absl::StatusOr<ExperimentConfig> ExperimentConfigFromFlags() {
  return CheckedExperimentConfig(ExperimentFlagTexts());
}

}  // namespace ponder::cli
