#include "cli/flag_values.h"

#include <utility>

#include "absl/flags/commandlineflag.h"
#include "absl/flags/internal/parse.h"
#include "absl/flags/reflection.h"

namespace ponder::cli {
namespace {

std::vector<std::string>& RecordedArgs() {
  static auto* args = new std::vector<std::string>();
  return *args;
}

}  // namespace

std::string FlagValue(std::string_view name) {
  absl::CommandLineFlag* flag =
      absl::FindCommandLineFlag(absl::string_view(name.data(), name.size()));
  return flag == nullptr ? std::string() : flag->CurrentValue();
}

bool FlagGivenOnCommandLine(std::string_view name) {
  // Abseil 20220623 has no public way to ask this.
  return absl::flags_internal::WasPresentOnCommandLine(
      absl::string_view(name.data(), name.size()));
}

void RecordCommandLine(std::vector<std::string> args) {
  RecordedArgs() = std::move(args);
}

std::vector<std::string> FlagValues(std::string_view name) {
  std::vector<std::string> values;
  const std::vector<std::string>& args = RecordedArgs();
  for (size_t i = 0; i < args.size(); ++i) {
    std::string_view arg = args[i];
    if (arg == "--") break;
    if (arg.size() < 2 || arg[0] != '-') continue;
    arg.remove_prefix(arg[1] == '-' ? 2 : 1);
    if (arg.substr(0, name.size()) != name) continue;
    arg.remove_prefix(name.size());
    if (!arg.empty() && arg[0] == '=') {
      values.emplace_back(arg.substr(1));
    } else if (arg.empty() && i + 1 < args.size()) {
      values.push_back(args[++i]);
    }
  }
  if (values.empty() && FlagGivenOnCommandLine(name)) {
    values.push_back(FlagValue(name));
  }
  return values;
}

}  // namespace ponder::cli
