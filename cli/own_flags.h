// The values of a subcommand's own flags (OwnFlag, cli/subcommand.h): main()
// takes them off the command line before absl parses the rest, so that
// `ponder serve --bind` never reaches the learner's ABSL_FLAG of that name.
//
//   // main():
//   absl::StatusOr<std::vector<char*>> rest = TakeOwnFlags(command, args);
//   // the subcommand:
//   std::string bind = OwnFlagValue("bind");  // its default unless given
#ifndef PONDER_CLI_OWN_FLAGS_H_
#define PONDER_CLI_OWN_FLAGS_H_

#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "cli/subcommand.h"

namespace ponder::cli {

// `args` (the program, the subcommand and what follows) without `command`'s
// own flags, given as --name=value or --name value (one dash also; the last
// given counts), whose values OwnFlagValue then returns; InvalidArgument
// naming the flag for one given without a value. Nothing after "--" is a
// flag.
absl::StatusOr<std::vector<char*>> TakeOwnFlags(const Subcommand& command,
                                                const std::vector<char*>& args);

// The value of the own flag `name` of the command TakeOwnFlags took them
// for: the command line's, or its default; "" for a name it has none by.
std::string OwnFlagValue(std::string_view name);

}  // namespace ponder::cli

#endif  // PONDER_CLI_OWN_FLAGS_H_
