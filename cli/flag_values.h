// The current text of named flags and whether the command line gave them,
// for code that reads flags by name: the experiment settings' table
// (cli/experiment_flags.h) and `ponder sweep`'s presets, which fill in only
// what the command line did not give.
//
//   std::string budget = FlagValue("budget");  // "1m"
//   if (!FlagGivenOnCommandLine("budget_kind")) ...
#ifndef PONDER_CLI_FLAG_VALUES_H_
#define PONDER_CLI_FLAG_VALUES_H_

#include <string>
#include <string_view>

namespace ponder::cli {

// The current value of the flag as text (absl's syntax for its type), or ""
// if the binary defines none by that name.
std::string FlagValue(std::string_view name);

// Whether the flag was given on the command line (even at its default
// value, so that --budget_kind=wall overrides a preset's modeled budget).
bool FlagGivenOnCommandLine(std::string_view name);

}  // namespace ponder::cli

#endif  // PONDER_CLI_FLAG_VALUES_H_
