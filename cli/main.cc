// `ponder SUBCOMMAND [--flags] [args]`: the single entry point of Ponder.
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "absl/flags/commandlineflag.h"
#include "absl/flags/parse.h"
#include "absl/flags/reflection.h"
#include "absl/flags/usage.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "cli/flag_values.h"
#include "cli/own_flags.h"
#include "cli/subcommand.h"
#include "common/file_limit.h"
#include "pybridge/python_environment.h"
#include "settings/experiment_config.h"
#include "settings/experiment_settings.h"
#include "transport/protobuf_log.h"

namespace ponder::cli {

// Defined in the subcommands' own files; add new ones to kSubcommands.
extern const Subcommand kActorCommand;
extern const Subcommand kCalibrateCommand;
extern const Subcommand kCheckEnvCommand;
extern const Subcommand kCompareCommand;
extern const Subcommand kDiagnoseCommand;
extern const Subcommand kEvalCommand;
extern const Subcommand kKeygenCommand;
extern const Subcommand kLearnerCommand;
extern const Subcommand kProbeCommand;
extern const Subcommand kRolloutCommand;
extern const Subcommand kRunCommand;
extern const Subcommand kSweepCommand;
extern const Subcommand kServeCommand;
extern const Subcommand kTuneCommand;
extern const Subcommand kPlotCommand;

namespace {

const std::vector<const Subcommand*> kSubcommands = {
    &kRolloutCommand, &kRunCommand,       &kSweepCommand,    &kTuneCommand,
    &kCompareCommand, &kEvalCommand,      &kDiagnoseCommand, &kPlotCommand,
    &kServeCommand,   &kLearnerCommand,   &kActorCommand,    &kProbeCommand,
    &kKeygenCommand,  &kCalibrateCommand, &kCheckEnvCommand,
};

std::string Usage() {
  std::string usage = "usage: ponder SUBCOMMAND [--flag=value ...]\n\n";
  for (const Subcommand* command : kSubcommands) {
    absl::StrAppend(&usage, "  ", std::string(command->name), "\t",
                    std::string(command->summary), "\n");
  }
  absl::StrAppend(&usage,
                  "\n`ponder SUBCOMMAND --help` describes its flags; "
                  "`ponder flags SUBCOMMAND` lists their names.\n");
  return usage;
}

const Subcommand* Find(std::string_view name) {
  for (const Subcommand* command : kSubcommands) {
    if (command->name == name) return command;
  }
  return nullptr;
}

// `ponder SUBCOMMAND --help`: that subcommand's flags only, with their help
// text and defaults (absl's own --help would list every subcommand's flags).
std::string SubcommandHelp(const Subcommand& command) {
  std::string help = absl::StrCat("usage: ponder ", std::string(command.name),
                                  " [--flag=value ...]\n  ",
                                  std::string(command.summary), "\n\nflags:\n");
  for (std::string_view name : command.flags) {
    const absl::CommandLineFlag* flag =
        absl::FindCommandLineFlag(std::string(name));
    if (flag == nullptr) continue;
    absl::StrAppend(&help, "  --", std::string(name), "  ", flag->Help(),
                    "\n      default: ", flag->DefaultValue(), "\n");
  }
  for (const OwnFlag& flag : command.own_flags) {
    absl::StrAppend(&help, "  --", std::string(flag.name), "  ",
                    std::string(flag.help),
                    "\n      default: ", std::string(flag.default_value), "\n");
  }
  return help;
}

bool AsksForHelp(int argc, char** argv) {
  for (int i = 2; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0)
      return true;
  }
  return false;
}

bool IsAbseilFlag(std::string_view name) {
  return name == "help" || name == "helpfull" || name == "helpshort" ||
         name == "version" || name == "flagfile" || name == "fromenv" ||
         name == "tryfromenv" || name == "undefok";
}

// Returns the first flag in argv that `command` does not accept, or "".
std::string_view ForeignFlag(const Subcommand& command, int argc, char** argv) {
  for (int i = 2; i < argc; ++i) {
    std::string_view arg = argv[i];
    if (arg == "--") break;
    if (arg.size() < 2 || arg[0] != '-') continue;
    arg.remove_prefix(arg[1] == '-' ? 2 : 1);
    std::string_view name = arg.substr(0, arg.find('='));
    if (name.substr(0, 2) == "no") {
      // --noflag negates a boolean flag.
      std::string_view positive = name.substr(2);
      for (std::string_view allowed : command.flags) {
        if (allowed == positive) name = positive;
      }
    }
    if (IsAbseilFlag(name)) continue;
    bool known = false;
    for (std::string_view allowed : command.flags) known |= allowed == name;
    if (!known) return name;
  }
  return "";
}

// The first --name=value on the command line whose flag cannot take the
// value, as an error saying what the flag takes; "" if there is none. absl
// would exit with code 1 and, for most types, not say; a usage error exits
// with 2. (Checking sets the flag, as parsing the command line does next.)
std::string BadFlagValue(int argc, char** argv) {
  for (int i = 2; i < argc; ++i) {
    const absl::string_view arg = argv[i];
    if (arg == "--") break;
    const size_t equals = arg.find('=');
    if (arg.size() < 2 || arg[0] != '-' || equals == absl::string_view::npos) {
      continue;
    }
    const size_t dashes = arg[1] == '-' ? 2 : 1;
    const std::string name(arg.substr(dashes, equals - dashes));
    const absl::string_view value = arg.substr(equals + 1);
    // absl's own (--flagfile reads its file when the command line is
    // parsed) are left to it.
    if (IsAbseilFlag(name)) continue;
    absl::CommandLineFlag* flag = absl::FindCommandLineFlag(name);
    std::string error;
    if (flag == nullptr || flag->ParseFrom(value, &error)) continue;
    if (const ExperimentSetting* setting = FindExperimentSetting(name);
        setting != nullptr) {
      ExperimentConfig scratch;
      if (absl::Status parsed = setting->parse(value, &scratch); !parsed.ok()) {
        return std::string(parsed.message());
      }
    }
    // absl's error names the flag and the value.
    return error.empty() ? absl::StrCat("--", name, " cannot be '", value, "'")
                         : error;
  }
  return "";
}

}  // namespace
}  // namespace ponder::cli

int main(int argc, char** argv) {
  using ponder::cli::Subcommand;
  // Every subcommand that takes --env takes python:FILE.py:CLASS too.
  ponder::RegisterPythonEnvironments();
  absl::SetProgramUsageMessage(ponder::cli::Usage());
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 ||
      std::strcmp(argv[1], "help") == 0) {
    std::fputs(ponder::cli::Usage().c_str(), argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  // `ponder flags SUBCOMMAND`: the accepted flag names, one per line, so that
  // deployment manifests can be checked against the real binary.
  if (std::strcmp(argv[1], "flags") == 0) {
    const Subcommand* listed = argc == 3 ? ponder::cli::Find(argv[2]) : nullptr;
    if (listed == nullptr) {
      std::fprintf(stderr, "usage: ponder flags SUBCOMMAND\n");
      return 2;
    }
    for (std::string_view flag : listed->flags) {
      std::printf("%.*s\n", static_cast<int>(flag.size()), flag.data());
    }
    for (const ponder::cli::OwnFlag& flag : listed->own_flags) {
      std::printf("%.*s\n", static_cast<int>(flag.name.size()),
                  flag.name.data());
    }
    return 0;
  }
  const Subcommand* command = ponder::cli::Find(argv[1]);
  if (command == nullptr) {
    std::fprintf(stderr, "ponder: unknown subcommand '%s'\n\n%s", argv[1],
                 ponder::cli::Usage().c_str());
    return 2;
  }
  if (ponder::cli::AsksForHelp(argc, argv)) {
    std::fputs(ponder::cli::SubcommandHelp(*command).c_str(), stdout);
    return 0;
  }
  // The subcommand's own flags never reach absl, which holds another
  // subcommand's flag by the same name.
  absl::StatusOr<std::vector<char*>> rest = ponder::cli::TakeOwnFlags(
      *command, std::vector<char*>(argv, argv + argc));
  if (!rest.ok()) {
    std::fprintf(stderr, "ponder %s: %s\n", argv[1],
                 std::string(rest.status().message()).c_str());
    return 2;
  }
  argc = static_cast<int>(rest->size());
  argv = rest->data();
  std::string_view foreign = ponder::cli::ForeignFlag(*command, argc, argv);
  if (!foreign.empty()) {
    std::vector<std::string> accepted(command->flags.begin(),
                                      command->flags.end());
    for (const ponder::cli::OwnFlag& flag : command->own_flags) {
      accepted.emplace_back(flag.name);
    }
    std::fprintf(stderr, "ponder %s: unknown flag --%.*s (accepted: --%s)\n",
                 argv[1], static_cast<int>(foreign.size()), foreign.data(),
                 absl::StrJoin(accepted, ", --").c_str());
    return 2;
  }
  if (std::string bad = ponder::cli::BadFlagValue(argc, argv); !bad.empty()) {
    std::fprintf(stderr, "ponder %s: %s\n", argv[1], bad.c_str());
    return 2;
  }
  // Whatever peers send, the log grows by a bounded amount (protobuf logs
  // every string that is not UTF-8), and the learner keeps descriptors for
  // its own files however many connections arrive.
  ponder::RouteProtobufLogs();
  ponder::RaiseOpenFileLimit();
  ponder::cli::RecordCommandLine(
      std::vector<std::string>(argv + 2, argv + argc));
  // Parse as if the subcommand were the program name.
  std::vector<char*> positional = absl::ParseCommandLine(argc - 1, argv + 1);
  positional.erase(positional.begin());
  return command->run(positional);
}
