// `ponder check-env`: checks one environment the way Ponder relies on it
// (envs/env_check.h) and prints the report: each check PASS or FAIL with
// what it found, then the costs of step, save and restore. Exit 0 only if
// every check passed, 1 if one failed, 2 if the environment cannot be made.
//
//   ponder check-env --env=plugin:build/examples/catch.so
//   ponder check-env --env=mountaincar --reward=classic
#include <cstdio>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "cli/env_flags.h"
#include "cli/subcommand.h"
#include "envs/env_check.h"

namespace ponder::cli {
namespace {

int RunCheckEnv(const std::vector<char*>& args) {
  if (!args.empty()) {
    std::fprintf(stderr, "ponder check-env: unexpected argument '%s'\n",
                 args.front());
    return 2;
  }
  absl::StatusOr<EnvConfig> config = EnvConfigFromFlags();
  absl::StatusOr<EnvCheckReport> report =
      config.ok()
          ? CheckEnvironment(*config,
                             EnvCheckOptions{.seed = absl::GetFlag(FLAGS_seed)})
          : config.status();
  if (!report.ok()) {
    std::fprintf(stderr, "ponder check-env: --env=%s: %s\n",
                 config.ok() ? config->Canonical().c_str() : "",
                 std::string(report.status().message()).c_str());
    return 2;
  }
  std::fputs(report->Text().c_str(), stdout);
  return std::fflush(stdout) == 0 && report->passed() ? 0 : 1;
}

std::vector<std::string_view> CheckEnvFlags() {
  std::vector<std::string_view> flags(std::begin(kEnvFlags),
                                      std::end(kEnvFlags));
  flags.push_back("seed");
  return flags;
}

}  // namespace

extern const Subcommand kCheckEnvCommand;
const Subcommand kCheckEnvCommand = {
    "check-env",
    "check an environment (determinism, exact save/restore, bounds, time "
    "limit) and print its costs",
    CheckEnvFlags(),
    &RunCheckEnv,
};

}  // namespace ponder::cli
