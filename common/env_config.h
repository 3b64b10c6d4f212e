// Names an environment and its options, as plain data.
//
// Lives in common/ so that settings structs, messages and logs can carry it
// without depending on the environments themselves; envs/registry.h turns it
// into an Environment.
#ifndef PONDER_COMMON_ENV_CONFIG_H_
#define PONDER_COMMON_ENV_CONFIG_H_

#include <map>
#include <string>

namespace ponder {

struct EnvConfig {
  std::string name;
  // Option name -> value, e.g. {"time_limit", "500"}. Only what the user set;
  // each environment applies its own defaults.
  std::map<std::string, std::string> options;

  // "name" or "name:key=value,key=value" with keys sorted; used in settings
  // hashes, snapshot owner tags and file names.
  std::string Canonical() const {
    std::string out = name;
    char separator = ':';
    for (const auto& [key, value] : options) {
      out += separator;
      out += key + "=" + value;
      separator = ',';
    }
    return out;
  }

  bool operator==(const EnvConfig&) const = default;
};

}  // namespace ponder

#endif  // PONDER_COMMON_ENV_CONFIG_H_
