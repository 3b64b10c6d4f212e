// Environments loaded from C plugins: `--env=plugin:PATH.so`, the options
// text of `--env_options` handed to the plugin's create(), `--time_limit`
// applied by Ponder (include/ponder_env_plugin.h is the ABI,
// docs/environments.md the guide).
//
//   PONDER_ASSIGN_OR_RETURN(
//       std::unique_ptr<Environment> env,
//       MakeEnvironment({"plugin:build/examples/catch.so",
//                        {{"options", "rows=8"}}}));
//
// The registry (envs/registry.h) sends every name starting with "plugin:"
// here. Options: `options` (the text for create(), default empty) and
// `time_limit` (default: the plugin's). Snapshots carry the plugin's saved
// bytes as their payload.
//
// Nothing a plugin returns is believed unchecked: every return code, every
// size, every observation (NaN, or outside the bounds the plugin declared)
// and reward (outside its range) becomes an error naming the plugin and the
// function. Reset(), Save(), Observe() and Diagnostics() cannot return an
// error (the Environment interface): a failure there puts the environment
// in a failed state whose error the next Step(), ResetTo() or Restore()
// returns, and a snapshot saved in it restores to that error. A successful
// reset, reset to a state or restore clears it.
#ifndef PONDER_ENVS_PLUGIN_ENVIRONMENT_H_
#define PONDER_ENVS_PLUGIN_ENVIRONMENT_H_

#include <memory>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "common/env_config.h"
#include "envs/env_registration.h"
#include "envs/environment.h"

namespace ponder {

inline constexpr std::string_view kPluginPrefix = "plugin:";

// Whether `name` names a plugin ("plugin:PATH").
bool IsPluginName(std::string_view name);

absl::StatusOr<std::unique_ptr<Environment>> MakePluginEnvironment(
    const EnvConfig& config);
// Loads the library and describes an instance made from the options.
absl::StatusOr<EnvSpec> DescribePluginEnvironment(const EnvConfig& config);
// The library file's content hash (PluginLibrary::file_hash()).
absl::StatusOr<std::string> PluginFileHash(const EnvConfig& config);

// Every plugin's registration. A plugin has no paper schedule of c: it
// takes CartPole's (0.8 to 0.05 over 500 steps), the paper's first
// experiment, unless --c_start, --c_end or --c_decay_steps say otherwise.
inline constexpr EnvRegistration kPluginRegistration = {
    .name = "plugin",
    .state_layout = "the state_size values the plugin's reset_to takes",
    .paper_exploration = {.c_start = 0.8, .c_end = 0.05, .c_decay_steps = 500},
    .make = &MakePluginEnvironment,
    .describe = &DescribePluginEnvironment,
    .file_hash = &PluginFileHash};

}  // namespace ponder

#endif  // PONDER_ENVS_PLUGIN_ENVIRONMENT_H_
