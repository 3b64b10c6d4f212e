// How the `ponder` binary's subcommands plug into its main().
//
// Each subcommand lives in its own `cli/<name>_command.cc`, which defines the
// ABSL_FLAGs only it reads and one `Subcommand` describing it. main() refuses
// flags that the chosen subcommand does not list, so a flag meant for another
// command is an error rather than silently ignored.
#ifndef PONDER_CLI_SUBCOMMAND_H_
#define PONDER_CLI_SUBCOMMAND_H_

#include <string_view>
#include <vector>

namespace ponder::cli {

struct Subcommand {
  std::string_view name;
  std::string_view summary;
  // Flags this subcommand reads, without the leading dashes.
  std::vector<std::string_view> flags;
  // Runs after the flags are parsed; `args` are the positional arguments
  // following the subcommand name. Returns the process exit code.
  int (*run)(const std::vector<char*>& args);
};

// The flags every environment-making command shares (see env_flags.h).
inline constexpr std::string_view kEnvFlags[] = {"env", "time_limit", "reward",
                                                 "episode", "env_options"};

}  // namespace ponder::cli

#endif  // PONDER_CLI_SUBCOMMAND_H_
