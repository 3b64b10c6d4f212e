#include "cli/own_flags.h"

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace ponder::cli {
namespace {

std::map<std::string, std::string, std::less<>>& OwnValues() {
  static auto* values = new std::map<std::string, std::string, std::less<>>();
  return *values;
}

// The own flag `arg` names ("--bind=x", "-bind"), if any, and the text
// after its name ("=x", "").
std::optional<std::pair<const OwnFlag*, std::string_view>> Named(
    const Subcommand& command, std::string_view arg) {
  if (arg.size() < 2 || arg[0] != '-') return std::nullopt;
  arg.remove_prefix(arg[1] == '-' ? 2 : 1);
  const std::string_view name = arg.substr(0, arg.find('='));
  for (const OwnFlag& flag : command.own_flags) {
    if (flag.name == name) return std::pair(&flag, arg.substr(name.size()));
  }
  return std::nullopt;
}

}  // namespace

absl::StatusOr<std::vector<char*>> TakeOwnFlags(
    const Subcommand& command, const std::vector<char*>& args) {
  std::map<std::string, std::string, std::less<>>& values = OwnValues();
  values.clear();
  for (const OwnFlag& flag : command.own_flags) {
    values[std::string(flag.name)] = std::string(flag.default_value);
  }
  std::vector<char*> rest;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (arg == "--") {
      rest.insert(rest.end(), args.begin() + i, args.end());
      break;
    }
    const auto named = i < 2 ? std::nullopt : Named(command, arg);
    if (!named.has_value()) {
      rest.push_back(args[i]);
      continue;
    }
    const auto& [flag, after] = *named;
    if (after.empty() && i + 1 == args.size()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--", std::string(flag->name), " needs a value: --",
          std::string(flag->name), "=", std::string(flag->default_value)));
    }
    values[std::string(flag->name)] =
        after.empty() ? std::string(args[++i]) : std::string(after.substr(1));
  }
  return rest;
}

std::string OwnFlagValue(std::string_view name) {
  const auto& values = OwnValues();
  const auto found = values.find(name);
  return found == values.end() ? std::string() : found->second;
}

}  // namespace ponder::cli
