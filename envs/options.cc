#include "envs/options.h"

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/checksum.h"

namespace ponder {

absl::Status CheckOptionNames(
    const EnvConfig& config, std::initializer_list<absl::string_view> allowed) {
  for (const auto& [key, value] : config.options) {
    bool known = false;
    for (absl::string_view name : allowed) known |= name == key;
    if (!known) {
      return absl::InvalidArgumentError(absl::StrCat(
          config.name, " has no option '", key, "' (valid options: ",
          allowed.size() == 0 ? "none" : absl::StrJoin(allowed, ", "), ")"));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<int> IntOption(const EnvConfig& config, absl::string_view key,
                              int default_value, int min, int max) {
  const auto it = config.options.find(std::string(key));
  if (it == config.options.end()) return default_value;
  int value = 0;
  if (!absl::SimpleAtoi(it->second, &value) || value < min || value > max) {
    return absl::InvalidArgumentError(
        absl::StrCat(config.name, " option ", key, "='", it->second,
                     "': expected an integer in [", min, ", ", max, "]"));
  }
  return value;
}

absl::StatusOr<std::string> ChoiceOption(
    const EnvConfig& config, absl::string_view key,
    absl::string_view default_value,
    std::initializer_list<absl::string_view> choices) {
  const auto it = config.options.find(std::string(key));
  if (it == config.options.end()) return std::string(default_value);
  for (absl::string_view choice : choices) {
    if (choice == it->second) return it->second;
  }
  return absl::InvalidArgumentError(
      absl::StrCat(config.name, " option ", key, "='", it->second,
                   "': expected one of ", absl::StrJoin(choices, ", ")));
}

uint64_t SnapshotOwner(const EnvConfig& resolved) {
  return Checksum64(resolved.Canonical());
}

}  // namespace ponder
