// The current text of named flags and whether the command line gave them,
// for code that reads flags by name: the experiment settings' table
// (cli/experiment_flags.h) and `ponder sweep`'s presets, which fill in only
// what the command line did not give; and every value of a flag that may be
// repeated (`ponder sweep --grid=a=1,2 --grid=b=3,4`), which absl, keeping
// the last, cannot give.
//
//   std::string budget = FlagValue("budget");  // "1m"
//   if (!FlagGivenOnCommandLine("budget_kind")) ...
//   for (const std::string& axis : FlagValues("grid")) ...
#ifndef PONDER_CLI_FLAG_VALUES_H_
#define PONDER_CLI_FLAG_VALUES_H_

#include <string>
#include <string_view>
#include <vector>

namespace ponder::cli {

// The current value of the flag as text (absl's syntax for its type), or ""
// if the binary defines none by that name.
std::string FlagValue(std::string_view name);

// Whether the flag was given on the command line (even at its default
// value, so that --budget_kind=wall overrides a preset's modeled budget).
bool FlagGivenOnCommandLine(std::string_view name);

// Keeps the command line for FlagValues: main() calls it once with the
// subcommand's arguments, before they are parsed.
void RecordCommandLine(std::vector<std::string> args);

// Every value the command line gave the flag, in order, as --name=value or
// --name value; if it gave none but a --flagfile did, the flag's value
// (absl keeps a flagfile's last); none if the flag was not given.
std::vector<std::string> FlagValues(std::string_view name);

}  // namespace ponder::cli

#endif  // PONDER_CLI_FLAG_VALUES_H_
