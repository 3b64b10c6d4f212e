#include "settings/experiment_settings.h"

#include <cmath>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "absl/flags/marshalling.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/time/time.h"
#include "common/requirement.h"
#include "common/shortest_decimal.h"
#include "common/status_macros.h"
#include "envs/registry.h"
#include "planning/planning_rules.h"

namespace ponder {
namespace {

using Config = ExperimentConfig;

template <typename T>
constexpr bool kIsOptional = false;
template <typename T>
constexpr bool kIsOptional<std::optional<T>> = true;

// What the text of a flag of type T must be, for "--name must be ...". A
// type without an overload here does not compile.
absl::string_view Syntax(const int*) { return "an integer"; }
absl::string_view Syntax(const int64_t*) { return "an integer"; }
absl::string_view Syntax(const uint64_t*) { return "an integer >= 0"; }
absl::string_view Syntax(const double*) { return "a number"; }
absl::string_view Syntax(const bool*) { return "true or false"; }
absl::string_view Syntax(const std::string*) { return "text"; }
absl::string_view Syntax(const absl::Duration*) {
  return "a duration such as 60s, 500s or 2m";
}
absl::string_view Syntax(const BudgetKind*) { return "wall, cpu or modeled"; }
absl::string_view Syntax(const Schedule*) { return "sync or async"; }
absl::string_view Syntax(const std::optional<Schedule>*) {
  return "sync, async or auto";
}
absl::string_view Syntax(const ValueTarget*) { return "search or return"; }
template <typename T>
absl::string_view Syntax(const std::optional<T>*) {
  return Syntax(static_cast<const T*>(nullptr));
}
template <typename T>
absl::string_view SyntaxOf() {
  return Syntax(static_cast<const T*>(nullptr));
}

// A value's text: its flag type's, but a double's shortest exact decimal
// (as the settings hash has always written them).
template <typename T>
std::string Print(const T& value) {
  if constexpr (std::is_same_v<T, double>) {
    return ShortestDecimal(value);
  } else {
    return absl::UnparseFlag<T>(value);
  }
}

template <typename T>
bool Scan(absl::string_view text, T* value) {
  std::string error;
  return absl::ParseFlag<T>(text, value, &error);
}

// A value in config.json: numbers, booleans and text as themselves, a
// duration as seconds, an empty optional as null, an enum by name.
template <typename T>
Json ToJsonValue(const T& value) {
  if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, std::string>) {
    return value;
  } else if constexpr (std::is_same_v<T, absl::Duration>) {
    return absl::ToDoubleSeconds(value);
  } else if constexpr (kIsOptional<T>) {
    return value.has_value() ? ToJsonValue(*value) : Json();
  } else {
    return Print(value);
  }
}

template <typename T>
absl::StatusOr<T> FromJsonValue(const Json& json, const std::string& what) {
  if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, std::string>) {
    return JsonAs<T>(json, what);
  } else if constexpr (std::is_same_v<T, absl::Duration>) {
    PONDER_ASSIGN_OR_RETURN(double seconds, JsonAs<double>(json, what));
    return absl::Seconds(seconds);
  } else if constexpr (kIsOptional<T>) {
    if (json.is_null()) return T();
    using Value = typename T::value_type;
    PONDER_ASSIGN_OR_RETURN(Value value, FromJsonValue<Value>(json, what));
    return T(std::move(value));
  } else {
    PONDER_ASSIGN_OR_RETURN(std::string name, JsonAs<std::string>(json, what));
    T value{};
    if (!Scan(name, &value)) {
      return absl::InvalidArgumentError(absl::StrCat(
          what, " must be ", SyntaxOf<T>(), " (got '", name, "')"));
    }
    return value;
  }
}

// How a setting's value, as a value of its flag's type T, is read from and
// written to a configuration.
template <typename T>
struct Accessor {
  std::function<T(const Config&)> get;
  std::function<void(T, Config*)> set;
  // An empty text keeps the configuration's value, and the flag's default
  // is empty: the value depends on the environment.
  bool empty_keeps = false;
};

template <typename T>
Accessor<T> Member(T Config::*member) {
  return {[member](const Config& config) { return config.*member; },
          [member](T value, Config* config) {
            config->*member = std::move(value);
          }};
}

// The planning rule's name (ExperimentConfig::planning).
Accessor<std::string> PlanningRuleName() {
  return {[](const Config& config) { return config.planning.rule; },
          [](std::string name, Config* config) {
            config->planning.rule = std::move(name);
          }};
}

// A rule's option, as its registration places it in PlanningOptions.
template <typename T>
Accessor<T> PlanningOption(const OptionField<T>& field) {
  return {
      [get = field.get](const Config& config) { return get(config.planning); },
      [set = field.set](T value, Config* config) {
        set(value, &config->planning);
      }};
}

// Seconds held as a double, given as a duration.
Accessor<absl::Duration> Seconds(double Config::*member) {
  return {
      [member](const Config& config) { return absl::Seconds(config.*member); },
      [member](absl::Duration value, Config* config) {
        config->*member = absl::ToDoubleSeconds(value);
      }};
}

// The same where 0 means the default and is written as an empty text.
Accessor<std::optional<absl::Duration>> SecondsOrDefault(
    double Config::*member) {
  return {[member](const Config& config) -> std::optional<absl::Duration> {
            if (config.*member == 0.0) return std::nullopt;
            return absl::Seconds(config.*member);
          },
          [member](std::optional<absl::Duration> value, Config* config) {
            config->*member =
                value.has_value() ? absl::ToDoubleSeconds(*value) : 0.0;
          }};
}

// A field whose default is the paper's for the environment.
template <typename T>
Accessor<T> ByEnvironment(T Config::*member) {
  Accessor<T> accessor = Member(member);
  accessor.empty_keeps = true;
  return accessor;
}

Accessor<std::string> EnvName() {
  return {[](const Config& config) { return config.env.name; },
          [](std::string name, Config* config) {
            config->env.name = std::move(name);
          }};
}

// An option of the environment (EnvConfig::options) as a T; unset (the
// environment's default) is empty. The option holds the T's text; one that
// is not (which only code can set, and the registry refuses) reads as unset.
template <typename T>
Accessor<std::optional<T>> EnvOption(std::string key) {
  return {[key](const Config& config) -> std::optional<T> {
            auto it = config.env.options.find(key);
            T value{};
            if (it == config.env.options.end() || !Scan(it->second, &value)) {
              return std::nullopt;
            }
            return value;
          },
          [key](std::optional<T> value, Config* config) {
            if (value.has_value()) {
              config->env.options[key] = Print(*value);
            } else {
              config->env.options.erase(key);
            }
          }};
}

enum Agreement { kLocal, kAgreed };

template <typename T>
ExperimentSetting Row(
    std::string name, Agreement agreement, Accessor<T> value,
    std::type_identity_t<std::optional<Requirement<T>>> requirement,
    std::string help) {
  constexpr bool kDuration = std::is_same_v<T, absl::Duration> ||
                             std::is_same_v<T, std::optional<absl::Duration>>;
  ExperimentSetting setting;
  setting.name = name;
  setting.help = std::move(help);
  setting.json_key = kDuration ? name + "_s" : name;
  setting.text = [get = value.get](const Config& config) {
    return Print(get(config));
  };
  setting.parse = [name, value](absl::string_view text,
                                Config* config) -> absl::Status {
    if (text.empty() && value.empty_keeps) return absl::OkStatus();
    T parsed{};
    if (!Scan(text, &parsed)) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--", name, " must be ", SyntaxOf<T>(), " (got '", text, "')"));
    }
    value.set(std::move(parsed), config);
    return absl::OkStatus();
  };
  setting.check = [name, get = value.get, text = setting.text,
                   requirement](const Config& config) -> absl::Status {
    if (!requirement.has_value() || requirement->met(get(config))) {
      return absl::OkStatus();
    }
    return absl::InvalidArgumentError(absl::StrCat("--", name, " must be ",
                                                   requirement->text, " (got '",
                                                   text(config), "')"));
  };
  if (agreement == kAgreed) setting.agreed_text = setting.text;
  setting.json = [get = value.get](const Config& config) {
    return ToJsonValue(get(config));
  };
  setting.from_json = [what = absl::StrCat("key '", setting.json_key, "'"),
                       set = value.set](const Json& json,
                                        Config* config) -> absl::Status {
    PONDER_ASSIGN_OR_RETURN(T parsed, FromJsonValue<T>(json, what));
    set(std::move(parsed), config);
    return absl::OkStatus();
  };
  setting.flag_default = value.empty_keeps ? "" : setting.text(Config());
  return setting;
}

// EnvironmentFileHash's form (envs/registry.h), or unset.
bool IsEmptyOrFileHash(const std::string& hash) {
  return hash.empty() ||
         (hash.size() == 16 &&
          hash.find_first_not_of("0123456789abcdef") == std::string::npos);
}

// "a, b or c".
std::string Alternatives(const std::vector<std::string>& names) {
  if (names.size() < 2) return absl::StrJoin(names, "");
  return absl::StrCat(absl::StrJoin(names.begin(), names.end() - 1, ", "),
                      " or ", names.back());
}

// --planning: a registered rule's name, refused when parsed (as other flags'
// syntax is), with the rules' summaries as its help.
ExperimentSetting PlanningRow() {
  std::vector<std::string> described;
  for (const RuleRegistration* rule : PlanningRules()) {
    described.push_back(
        rule->summary.empty()
            ? rule->name
            : absl::StrCat(rule->name, " (", rule->summary, ")"));
  }
  ExperimentSetting row =
      Row("planning", kAgreed, PlanningRuleName(), std::nullopt,
          absl::StrCat("How many traces each real step gets: ",
                       Alternatives(described), " (docs/planning.md)."));
  auto named = [names = Alternatives(PlanningRuleNames())](
                   absl::string_view what, const std::string& name,
                   Config* config) -> absl::Status {
    if (FindPlanningRule(name) == nullptr) {
      return absl::InvalidArgumentError(
          absl::StrCat(what, " must be ", names, " (got '", name, "')"));
    }
    config->planning.rule = name;
    return absl::OkStatus();
  };
  row.parse = [named](absl::string_view text, Config* config) {
    return named("--planning", std::string(text), config);
  };
  row.from_json = [named, what = absl::StrCat("key '", row.json_key, "'")](
                      const Json& json, Config* config) -> absl::Status {
    PONDER_ASSIGN_OR_RETURN(std::string name, JsonAs<std::string>(json, what));
    return named(what, name, config);
  };
  return row;
}

// A planning rule's option, checked as its registration says.
ExperimentSetting RuleOptionRow(const RuleOption& option) {
  ExperimentSetting row = std::visit(
      [&option](const auto& field) {
        return Row(option.name, kAgreed, PlanningOption(field), std::nullopt,
                   option.help);
      },
      option.field);
  row.check = [&option](const Config& config) {
    return CheckOption(option, config.planning);
  };
  return row;
}

std::vector<ExperimentSetting> MakeTable() {
  ExperimentSetting env =
      Row("env", kAgreed, EnvName(),
          Requirement<std::string>{
              "an environment name",
              [](const std::string& name) { return !name.empty(); }},
          absl::StrCat("Environment: ", absl::StrJoin(EnvironmentNames(), ", "),
                       ", or plugin:PATH.so, a C plugin "
                       "(docs/environments.md)."));
  env.agreed_text = [](const Config& config) { return config.env.Canonical(); };
  std::vector<ExperimentSetting> rows = {
      std::move(env),
      Row("time_limit", kLocal, EnvOption<int>("time_limit"), std::nullopt,
          "Episode step limit (default: the environment's; cartpole 200 = "
          "v0, 500 = v1)."),
      Row("reward", kLocal, EnvOption<std::string>("reward"), std::nullopt,
          "MountainCar reward: paper (+1 at goal, -0.005 per step; default) "
          "or classic (-1 per step)."),
      Row("episode", kLocal, EnvOption<std::string>("episode"), std::nullopt,
          "RaceCar episode rule: paper (20 steps; default) or upstream "
          "(physics counter > 1000, 21 steps)."),
      Row("env_options", kLocal, EnvOption<std::string>("options"),
          std::nullopt,
          "Options of an environment loaded from a plugin (--env=plugin:PATH), "
          "as one text handed to its create(), e.g. rows=8,columns=5 "
          "(docs/environments.md)."),
      Row("env_file_hash", kAgreed, Member(&Config::env_file_hash),
          Requirement<std::string>{"empty or 16 lowercase hex digits",
                                   &IsEmptyOrFileHash},
          "The content hash (XXH3-64) of a plugin's library: empty, it is "
          "the file's when the plugin is loaded; given, the file must have "
          "it. Actors with another build of the plugin are refused."),
      Row("seed", kAgreed, Member(&Config::seed), std::nullopt,
          "Random seed; the same seed and inputs give the same results on the "
          "same build."),
      Row("n_mcts", kAgreed, Member(&Config::n_mcts), AtLeast(1),
          "Search traces per real step (`ponder sweep` takes a "
          "comma-separated list)."),
  };
  rows.push_back(PlanningRow());
  for (const RuleRegistration* rule : PlanningRules()) {
    for (const RuleOption& option : rule->options) {
      rows.push_back(RuleOptionRow(option));
    }
  }
  for (
      ExperimentSetting& row : std::vector<ExperimentSetting>{
          Row("budget", kLocal, Seconds(&Config::budget_seconds),
              Requirement<absl::Duration>{"a positive duration",
                                          [](const absl::Duration& budget) {
                                            return budget >
                                                       absl::ZeroDuration() &&
                                                   budget !=
                                                       absl::InfiniteDuration();
                                          }},
              "The run's global time budget, a duration such as 60s, 500s, "
              "2m."),
          Row("budget_kind", kLocal, Member(&Config::budget_kind), std::nullopt,
              "wall: seconds on the learner's clock; cpu: CPU seconds of all "
              "processes together; modeled: what every operation costs under "
              "--cost_profile, summed over all processes (the same on every "
              "machine)."),
          Row("cost_profile", kLocal, Member(&Config::cost_profile),
              std::nullopt,
              "For --budget_kind=modeled: a built-in cost profile (paper2019: "
              "the "
              "original implementation's costs; native: this build's, measured "
              "by `ponder calibrate`; flops: network FLOPs plus a stated cost "
              "per "
              "environment step) or the path of a profile file."),
          Row("schedule", kLocal, Member(&Config::schedule), std::nullopt,
              "sync (the paper's: an actor waits for the training pass after "
              "each episode), async (actors never wait) or auto (sync with one "
              "actor, async with more)."),
          Row("actors", kLocal, Member(&Config::actors), AtLeast(1),
              "Actors the learner waits for before the budget starts."),
          // The ceilings only keep the layout's arithmetic and memory small;
          // what fits is the weights' message size (transport/wire_shape.h).
          Row("hidden_units", kAgreed, Member(&Config::hidden_units),
              InRange(1, 65536), "Units in each hidden layer of the network."),
          Row("hidden_layers", kAgreed, Member(&Config::hidden_layers),
              InRange(1, 1024), "Hidden layers of the network."),
          Row("learning_rate", kLocal, Member(&Config::learning_rate),
              FinitePositive(), "Adam's learning rate."),
          Row("adam_epsilon", kLocal, Member(&Config::adam_epsilon),
              FinitePositive(), "Adam's epsilon."),
          Row("max_global_norm", kLocal, Member(&Config::max_global_norm),
              FinitePositive(),
              "Gradients are clipped to this global norm before each update."),
          Row("batch_size", kLocal, Member(&Config::batch_size), AtLeast(1),
              "Samples per training update."),
          Row("replay_capacity", kLocal, Member(&Config::replay_capacity),
              AtLeast(1),
              "Samples the replay buffer keeps (first in, first out); at least "
              "--batch_size."),
          Row("c_start", kAgreed, ByEnvironment(&Config::c_start),
              FiniteAtLeast(0),
              "Exploration constant at step 0 (default: the paper's for the "
              "env)."),
          Row("c_end", kAgreed, ByEnvironment(&Config::c_end), FiniteAtLeast(0),
              "Exploration constant after the decay (default: the paper's)."),
          Row("c_decay_steps", kAgreed, ByEnvironment(&Config::c_decay_steps),
              AtLeast<int64_t>(0),
              "Real steps over which c decays linearly (default: the "
              "paper's)."),
          Row("argmax_actions", kAgreed, Member(&Config::argmax_actions),
              std::nullopt,
              "Act on the most visited root action instead of sampling from "
              "pi."),
          Row("value_target", kAgreed, Member(&Config::value_target),
              std::nullopt,
              "search: a step's value target is the search's root value (the "
              "paper's); return: the undiscounted return the episode got from "
              "that step on."),
          Row("updates_per_sample", kLocal, Member(&Config::updates_per_sample),
              FiniteAtLeast(0),
              "Async: training updates per new sample (0: the ratio of the "
              "sync "
              "schedule with a full buffer)."),
          Row("publish_every", kLocal, Member(&Config::publish_every),
              AtLeast(1),
              "Async: publish new weights every this many updates."),
          Row("max_weights_lag", kLocal, Member(&Config::max_weights_lag),
              AtLeast(0),
              "Async: drop samples planned with weights more than this many "
              "versions old."),
          Row("checkpoint_every", kLocal,
              SecondsOrDefault(&Config::checkpoint_every_seconds),
              Requirement<std::optional<absl::Duration>>{
                  "a duration >= 0",
                  [](const std::optional<absl::Duration>& every) {
                    return !every.has_value() ||
                           (*every >= absl::ZeroDuration() &&
                            *every != absl::InfiniteDuration());
                  }},
              "Budget time between intermediate checkpoints, a duration "
              "(default: 10% of the budget)."),
      }) {
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

const std::vector<ExperimentSetting>& ExperimentSettings() {
  static const auto* const settings =
      new std::vector<ExperimentSetting>(MakeTable());
  return *settings;
}

const ExperimentSetting* FindExperimentSetting(absl::string_view name) {
  for (const ExperimentSetting& setting : ExperimentSettings()) {
    if (setting.name == name) return &setting;
  }
  return nullptr;
}

std::vector<std::string> ToFlagArgs(const ExperimentConfig& config) {
  std::vector<std::string> args;
  for (const ExperimentSetting& setting : ExperimentSettings()) {
    args.push_back(absl::StrCat("--", setting.name, "=", setting.text(config)));
  }
  return args;
}

SettingTexts ToSettingTexts(const ExperimentConfig& config) {
  SettingTexts texts;
  for (const ExperimentSetting& setting : ExperimentSettings()) {
    texts[setting.name] = setting.text(config);
  }
  return texts;
}

absl::Status ApplySettingTexts(const SettingTexts& texts,
                               ExperimentConfig* config) {
  for (const auto& [name, text] : texts) {
    const ExperimentSetting* setting = FindExperimentSetting(name);
    if (setting == nullptr) {
      return absl::InvalidArgumentError(
          absl::StrCat("--", name, " is not an experiment setting"));
    }
    PONDER_RETURN_IF_ERROR(setting->parse(text, config));
  }
  return absl::OkStatus();
}

absl::Status ApplyFlagArgs(const std::vector<std::string>& args,
                           ExperimentConfig* config) {
  SettingTexts texts;
  for (const std::string& arg : args) {
    const size_t equals = arg.find('=');
    if (!arg.starts_with("--") || equals == std::string::npos) {
      return absl::InvalidArgumentError(
          absl::StrCat("'", arg, "' is not of the form --name=value"));
    }
    texts[arg.substr(2, equals - 2)] = arg.substr(equals + 1);
  }
  return ApplySettingTexts(texts, config);
}

Json SettingsToJson(const ExperimentConfig& config) {
  Json settings = Json::object();
  for (const ExperimentSetting& setting : ExperimentSettings()) {
    settings[setting.json_key] = setting.json(config);
  }
  return settings;
}

absl::StatusOr<ExperimentConfig> SettingsFromJson(const Json& settings) {
  if (!settings.is_object()) {
    return absl::InvalidArgumentError("the settings are not a JSON object");
  }
  ExperimentConfig config;
  for (const ExperimentSetting& setting : ExperimentSettings()) {
    PONDER_ASSIGN_OR_RETURN(const Json* value,
                            JsonFind(settings, setting.json_key));
    PONDER_RETURN_IF_ERROR(setting.from_json(*value, &config));
  }
  for (const auto& [key, value] : settings.items()) {
    bool known = false;
    for (const ExperimentSetting& setting : ExperimentSettings()) {
      known |= setting.json_key == key;
    }
    if (!known) {
      return absl::InvalidArgumentError(
          absl::StrCat("unknown setting '", key, "'"));
    }
  }
  return config;
}

}  // namespace ponder
