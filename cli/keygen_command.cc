// `ponder keygen`: writes a CURVE key pair, --out/--name.key (secret, mode
// 0600) and --out/--name.pub, for the learner's --curve_key, an actor's or
// probe's --curve_key, the learner's --authorized_keys directory and the
// peers' --learner_key (docs/security.md). Never replaces a key file.
#include <cstdio>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "cli/out_flag.h"
#include "cli/subcommand.h"
#include "transport/curve_keys.h"

ABSL_FLAG(std::string, name, "",
          "The key pair's name: keygen writes NAME.key and NAME.pub (letters, "
          "digits, '-', '_' and '.', not first).");

namespace ponder::cli {
namespace {

bool IsKeyName(const std::string& name) {
  if (name.empty() || name.front() == '.') return false;
  for (const char c : name) {
    if (!absl::ascii_isalnum(c) && c != '-' && c != '_' && c != '.') {
      return false;
    }
  }
  return true;
}

int RunKeygenMain(const std::vector<char*>& args) {
  const std::string dir = absl::GetFlag(FLAGS_out);
  const std::string name = absl::GetFlag(FLAGS_name);
  if (!args.empty() || dir.empty() || !IsKeyName(name)) {
    std::fprintf(stderr, "ponder keygen: %s\n",
                 !args.empty() ? "takes no arguments"
                 : dir.empty()
                     ? "--out must name the folder for the key files, e.g. "
                       "--out=keys"
                     : "--name must be a file name such as learner or actor "
                       "(letters, digits, '-', '_' and '.', not first)");
    return 2;
  }
  absl::StatusOr<CurveKeyPair> pair = GenerateCurveKeyPair();
  absl::Status status = pair.status();
  if (status.ok()) status = WriteCurveKeyPair(*pair, dir, name);
  if (!status.ok()) {
    std::fprintf(stderr, "ponder keygen: %s\n",
                 std::string(status.message()).c_str());
    return 1;
  }
  std::printf(
      "wrote %s/%s.key (secret: only its owner reads it) and %s/%s.pub "
      "(public: %s)\n",
      dir.c_str(), name.c_str(), dir.c_str(), name.c_str(),
      pair->public_key.c_str());
  return 0;
}

}  // namespace

extern const Subcommand kKeygenCommand;
const Subcommand kKeygenCommand = {
    "keygen",
    "write a CURVE key pair --out/--name.key and .pub for the learner and its "
    "peers",
    {"out", "name"},
    &RunKeygenMain,
};

}  // namespace ponder::cli
