// The one table of ExperimentConfig's settings (settings/experiment_config.h).
//
// Each row is one flag: its name, help and default; its text, what
// "--name=TEXT" holds (the syntax of the flag's type, absl/flags/
// marshalling.h); its range, which Validate() checks; whether an actor and
// its learner must agree on it (AgreedSettings(), the settings hash); and
// its typed value in config.json's "settings" (numbers as numbers, 64-bit
// integers exact, names as strings, durations as seconds under "<name>_s").
// What names, prints, reads or checks a setting goes through the table, so a
// new setting is a field of ExperimentConfig, a row of ExperimentSettings()
// and, because absl defines flags at compile time, a line in
// cli/experiment_flags.cc giving its flag's type. The rows of --planning and
// of the rules' options come from the rules' registrations
// (planning/planning_rules.h); --env's help lists the registry's
// environments (envs/registry.h).
//
//   std::vector<std::string> args = ToFlagArgs(config);  // a child's flags
//   ExperimentConfig back;
//   PONDER_RETURN_IF_ERROR(ApplyFlagArgs(args, &back));  // back == config
//   Json settings = SettingsToJson(config);              // config.json
//   PONDER_ASSIGN_OR_RETURN(ExperimentConfig read, SettingsFromJson(settings));
//
// Texts are exact: a setting's text reads back as its value (doubles in
// their shortest exact form; a duration as absl::Duration holds it, to a
// quarter nanosecond, like every duration a flag gives). An empty --c_start,
// --c_end or --c_decay_steps keeps the value already in the configuration:
// those flags default to the paper's schedule for the environment, which
// experiment/paper_defaults.h fills in.
#ifndef PONDER_SETTINGS_EXPERIMENT_SETTINGS_H_
#define PONDER_SETTINGS_EXPERIMENT_SETTINGS_H_

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/json.h"
#include "settings/experiment_config.h"

namespace ponder {

struct ExperimentSetting {
  std::string name;          // the flag's, without the dashes
  std::string help;          // the flag's help
  std::string flag_default;  // the flag's default, as text
  std::string json_key;      // its key in config.json's "settings"

  // Its text in a configuration.
  std::function<std::string(const ExperimentConfig&)> text;
  // Sets it from text; InvalidArgument "--name must be ... (got 'TEXT')".
  std::function<absl::Status(absl::string_view, ExperimentConfig*)> parse;
  // Validate()'s range check of it, the error naming the flag.
  std::function<absl::Status(const ExperimentConfig&)> check;
  // Its value in AgreedSettings(), set only if actor and learner must agree
  // on it: its text, but the environment's is EnvConfig::Canonical(), which
  // holds the options too.
  std::function<std::string(const ExperimentConfig&)> agreed_text;
  // Its value in config.json's "settings", and back; errors name the key.
  std::function<Json(const ExperimentConfig&)> json;
  std::function<absl::Status(const Json&, ExperimentConfig*)> from_json;
};

// Every setting, in a fixed order: the environment's first, then as the flag
// lists show them.
const std::vector<ExperimentSetting>& ExperimentSettings();
// The row of the flag called `name`, or nullptr.
const ExperimentSetting* FindExperimentSetting(absl::string_view name);

// Setting name -> text, e.g. {"n_mcts", "8"}.
using SettingTexts = std::map<std::string, std::string>;

// "--name=TEXT" for every setting, in table order.
std::vector<std::string> ToFlagArgs(const ExperimentConfig& config);
// The same as a map.
SettingTexts ToSettingTexts(const ExperimentConfig& config);

// Sets each named setting from its text; the others keep their values. A
// name that is no setting or a text that does not parse is InvalidArgument
// naming the flag. Does not Validate().
absl::Status ApplySettingTexts(const SettingTexts& texts,
                               ExperimentConfig* config);
// ApplySettingTexts of "--name=TEXT" arguments (a later one wins, as on a
// command line); InvalidArgument for an argument of another form.
absl::Status ApplyFlagArgs(const std::vector<std::string>& args,
                           ExperimentConfig* config);

// config.json's "settings": every setting under its key.
Json SettingsToJson(const ExperimentConfig& config);
// The configuration `settings` records. A missing or unknown key, or a value
// of the wrong type, is an error naming the key. Does not Validate().
absl::StatusOr<ExperimentConfig> SettingsFromJson(const Json& settings);

}  // namespace ponder

#endif  // PONDER_SETTINGS_EXPERIMENT_SETTINGS_H_
