// `ponder calibrate`: measures this build's operation costs and writes them
// as the "native" cost profile (calibration/calibration.h), for
// --budget_kind=modeled --cost_profile=FILE: every built-in environment's,
// or with --env only that one's (an environment of one's own, which no
// built-in profile prices). Run it on a quiet machine:
//
//   ponder calibrate --out=native.json
//   ponder calibrate --env=python:my_env.py:MyEnv --out=my_env.json
//   ponder run --budget_kind=modeled --cost_profile=my_env.json ...
#include <cstdio>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "budget/cost_profile.h"
#include "calibration/calibration.h"
#include "cli/env_flags.h"
#include "cli/flag_values.h"
#include "cli/out_flag.h"
#include "cli/subcommand.h"
#include "common/file_util.h"
#include "common/json.h"

ABSL_FLAG(double, batch_seconds, 0.1,
          "CPU seconds of each measurement batch (the median of --batches "
          "is kept).");
ABSL_FLAG(int, batches, 5, "Batches per measurement, >= 1.");

namespace ponder::cli {
namespace {

int Fail(const absl::Status& status, int code) {
  std::fprintf(stderr, "ponder calibrate: %s\n",
               std::string(status.message()).c_str());
  return code;
}

int CalibrateMain(const std::vector<char*>& args) {
  if (!args.empty()) {
    return Fail(absl::InvalidArgumentError(
                    absl::StrCat("unexpected argument '", args[0], "'")),
                2);
  }
  CalibrationOptions options;
  options.batch_seconds = absl::GetFlag(FLAGS_batch_seconds);
  options.batches = absl::GetFlag(FLAGS_batches);
  if (!(options.batch_seconds > 0.0) || options.batches < 1) {
    return Fail(absl::InvalidArgumentError(
                    "--batch_seconds must be > 0 and --batches >= 1"),
                2);
  }
  if (FlagGivenOnCommandLine("env")) {
    absl::StatusOr<EnvConfig> env = EnvConfigFromFlags();
    if (!env.ok()) return Fail(env.status(), 2);
    options.environments = {*env};
  }
  absl::StatusOr<Json> profile = CalibrateNativeProfile(options);
  if (!profile.ok()) return Fail(profile.status(), 1);
  const std::string text = DumpJson(*profile) + "\n";
  // What is written must load as a profile.
  if (absl::Status valid = CostProfile::Parse(text, "calibrated").status();
      !valid.ok()) {
    return Fail(valid, 1);
  }
  const std::string out = absl::GetFlag(FLAGS_out);
  if (out.empty()) {
    std::fputs(text.c_str(), stdout);
    return 0;
  }
  if (absl::Status written = WriteFileAtomically(out, text); !written.ok()) {
    return Fail(written, 1);
  }
  std::printf("wrote the native cost profile to %s\n", out.c_str());
  return 0;
}

std::vector<std::string_view> CalibrateFlags() {
  std::vector<std::string_view> flags(std::begin(kEnvFlags),
                                      std::end(kEnvFlags));
  flags.insert(flags.end(), {"out", "batch_seconds", "batches"});
  return flags;
}

}  // namespace

extern const Subcommand kCalibrateCommand = {
    .name = "calibrate",
    .summary = "measure this build's operation costs as a cost profile",
    .flags = CalibrateFlags(),
    .run = CalibrateMain,
};

}  // namespace ponder::cli
