// `ponder rollout`: steps one environment through a given action sequence and
// prints one JSON object per line, for checking environments by hand and
// against the originals.
//
//   ponder rollout --env=cartpole --init_state=0.01,0,-0.02,0 --actions=0,1,1
//   {"t":0,"obs":[0.01,0,-0.02,0],"terminated":false,"truncated":false}
//   {"t":1,"action":0,"obs":[...],"reward":1,"terminated":false,...}
//
// Line t=0 is the state after reset. Every line also carries the
// environment's Diagnostics() (racecar: car pose and ball position; acrobot:
// its internal state). Numbers are written so that they parse back to the
// same doubles.
//
// Actions left over when the episode ends (terminated or truncated) are not
// applied: the tool stops, says how many it skipped on stderr and exits 0, so
// a fixed sequence can be replayed against any start.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "cli/env_flags.h"
#include "cli/subcommand.h"
#include "common/json.h"
#include "common/status_macros.h"
#include "envs/registry.h"

namespace ponder::cli {
namespace {

// Each registered environment's state layout.
const std::string& InitStateHelp() {
  static const auto* const help = [] {
    std::vector<std::string> layouts;
    for (const EnvRegistration* environment : Environments()) {
      layouts.push_back(
          absl::StrCat(environment->name, ": ", environment->state_layout));
    }
    return new std::string(absl::StrCat(
        "Comma-separated initial state (", absl::StrJoin(layouts, "; "),
        "). Without it the environment resets from --seed; give one or the "
        "other."));
  }();
  return *help;
}

}  // namespace
}  // namespace ponder::cli

ABSL_FLAG(std::string, init_state, "", ponder::cli::InitStateHelp());
ABSL_FLAG(std::string, actions, "",
          "Comma-separated actions to apply, e.g. 0,1,1,0. Actions left when "
          "the episode ends are not applied (reported on stderr, exit 0).");

namespace ponder::cli {
namespace {

// Splits "a,b,c" into its fields; an empty flag is an empty list.
std::vector<std::string> Fields(const std::string& text) {
  if (text.empty()) return {};
  return absl::StrSplit(text, ',');
}

bool ParseField(absl::string_view field, double* value) {
  return absl::SimpleAtod(field, value);
}
bool ParseField(absl::string_view field, int* value) {
  return absl::SimpleAtoi(field, value);
}

// The comma-separated values of flag --`flag`; `kind` names T in errors.
template <typename T>
absl::StatusOr<std::vector<T>> ParseList(absl::string_view flag,
                                         const std::string& text,
                                         absl::string_view kind) {
  std::vector<T> values;
  for (const std::string& field : Fields(text)) {
    T value{};
    if (!ParseField(field, &value)) {
      return absl::InvalidArgumentError(
          absl::StrCat("--", flag, ": '", field, "' is not ", kind));
    }
    values.push_back(value);
  }
  return values;
}

absl::StatusOr<std::vector<int>> ParseActions(const std::string& text,
                                              int num_actions) {
  PONDER_ASSIGN_OR_RETURN(std::vector<int> actions,
                          ParseList<int>("actions", text, "an integer"));
  for (size_t i = 0; i < actions.size(); ++i) {
    if (actions[i] < 0 || actions[i] >= num_actions) {
      return absl::InvalidArgumentError(
          absl::StrCat("--actions: action ", actions[i], " at position ", i + 1,
                       " is outside [0, ", num_actions, ")"));
    }
  }
  return actions;
}

// The environment the flags describe. Option errors already name the option,
// which is also the flag's name.
absl::StatusOr<std::unique_ptr<Environment>> MakeFromFlags() {
  PONDER_ASSIGN_OR_RETURN(EnvConfig config, EnvConfigFromFlags());
  absl::StatusOr<std::unique_ptr<Environment>> env = MakeEnvironment(config);
  const std::vector<std::string> names = EnvironmentNames();
  if (!env.ok() &&
      std::find(names.begin(), names.end(), config.name) == names.end()) {
    return absl::InvalidArgumentError(
        absl::StrCat("--env: ", env.status().message()));
  }
  return env;
}

// Starts the episode from --init_state or --seed.
absl::Status ResetFromFlags(Environment* env) {
  const std::string init_state = absl::GetFlag(FLAGS_init_state);
  if (init_state.empty()) {
    env->Reset(absl::GetFlag(FLAGS_seed));
    return absl::OkStatus();
  }
  if (SeedGiven()) {
    return absl::InvalidArgumentError(
        "--seed and --init_state both given; use one");
  }
  PONDER_ASSIGN_OR_RETURN(
      std::vector<double> state,
      ParseList<double>("init_state", init_state, "a number"));
  absl::Status status = env->ResetTo(state);
  if (!status.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("--init_state: ", status.message()));
  }
  return absl::OkStatus();
}

void PrintLine(const Environment& env, int t, const int* action,
               const StepResult* step, bool terminated, bool truncated) {
  Json line = {{"t", t}};
  if (action != nullptr) line["action"] = *action;
  line["obs"] = env.Observation();
  if (step != nullptr) line["reward"] = step->reward;
  line["terminated"] = terminated;
  line["truncated"] = truncated;
  for (const NamedValue& value : env.Diagnostics()) {
    line[value.name] = value.value;
  }
  std::string text = DumpJson(line);
  text.push_back('\n');
  std::fwrite(text.data(), 1, text.size(), stdout);
}

// Returns the exit code: 2 for bad flags, 1 for a failure while stepping.
int RunRollout(const std::vector<char*>& args) {
  if (!args.empty()) {
    std::fprintf(stderr, "ponder rollout: unexpected argument '%s'\n",
                 args.front());
    return 2;
  }
  absl::StatusOr<std::unique_ptr<Environment>> env = MakeFromFlags();
  if (!env.ok()) {
    std::fprintf(stderr, "ponder rollout: %s\n",
                 std::string(env.status().message()).c_str());
    return 2;
  }
  absl::StatusOr<std::vector<int>> actions =
      ParseActions(absl::GetFlag(FLAGS_actions), (*env)->num_actions());
  absl::Status reset =
      actions.ok() ? ResetFromFlags(env->get()) : actions.status();
  if (!reset.ok()) {
    std::fprintf(stderr, "ponder rollout: %s\n",
                 std::string(reset.message()).c_str());
    return 2;
  }

  PrintLine(**env, 0, nullptr, nullptr, false, false);
  for (size_t i = 0; i < actions->size(); ++i) {
    absl::StatusOr<StepResult> step = (*env)->Step((*actions)[i]);
    if (!step.ok()) {
      std::fprintf(stderr, "ponder rollout: step %zu: %s\n", i + 1,
                   std::string(step.status().message()).c_str());
      return 1;
    }
    PrintLine(**env, static_cast<int>(i) + 1, &(*actions)[i], &*step,
              step->terminated, step->truncated);
    if (step->terminated || step->truncated) {
      const size_t skipped = actions->size() - i - 1;
      if (skipped > 0) {
        std::fprintf(stderr,
                     "ponder rollout: episode ended at t=%zu (%s); %zu "
                     "remaining action(s) not applied\n",
                     i + 1, step->terminated ? "terminated" : "truncated",
                     skipped);
      }
      break;
    }
  }
  return std::fflush(stdout) == 0 ? 0 : 1;
}

std::vector<std::string_view> RolloutFlags() {
  std::vector<std::string_view> flags(std::begin(kEnvFlags),
                                      std::end(kEnvFlags));
  flags.insert(flags.end(), {"seed", "init_state", "actions"});
  return flags;
}

}  // namespace

extern const Subcommand kRolloutCommand;
const Subcommand kRolloutCommand = {
    "rollout",
    "step one environment through --actions, one JSON line per step",
    RolloutFlags(),
    &RunRollout,
};

}  // namespace ponder::cli
