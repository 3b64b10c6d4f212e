// How the `ponder` binary's subcommands plug into its main().
//
// Each subcommand lives in its own `cli/<name>_command.cc`, which defines the
// ABSL_FLAGs only it reads and one `Subcommand` describing it. main() refuses
// flags that the chosen subcommand does not list, so a flag meant for another
// command is an error rather than silently ignored. A flag whose name
// another subcommand's ABSL_FLAG has is the subcommand's own flag (OwnFlag).
#ifndef PONDER_CLI_SUBCOMMAND_H_
#define PONDER_CLI_SUBCOMMAND_H_

#include <string_view>
#include <vector>

namespace ponder::cli {

// A flag of one subcommand under a name another subcommand's ABSL_FLAG
// already has (a binary defines each name once): `ponder serve --bind` is
// the HOST:PORT of its page, `ponder learner --bind` its ZeroMQ endpoint.
// main() takes it off the command line before absl parses the rest and
// shows it in the subcommand's --help with this text and default; the
// subcommand reads it with OwnFlagValue (cli/own_flags.h).
struct OwnFlag {
  std::string_view name;  // without the leading dashes
  std::string_view help;
  std::string_view default_value;
};

struct Subcommand {
  std::string_view name;
  std::string_view summary;
  // Flags this subcommand reads, without the leading dashes.
  std::vector<std::string_view> flags;
  // Runs after the flags are parsed; `args` are the positional arguments
  // following the subcommand name. Returns the process exit code.
  int (*run)(const std::vector<char*>& args);
  // Its own flags (above), which `flags` does not list.
  std::vector<OwnFlag> own_flags = {};
};

// The flags every environment-making command shares (see env_flags.h).
inline constexpr std::string_view kEnvFlags[] = {"env", "time_limit", "reward",
                                                 "episode", "env_options"};

}  // namespace ponder::cli

#endif  // PONDER_CLI_SUBCOMMAND_H_
