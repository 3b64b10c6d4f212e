// `ponder run`: one experiment, a learner and --actors actors on loopback,
// with live progress and the summary at the end (experiment/run_launcher.h).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "cli/experiment_flags.h"
#include "cli/out_flag.h"
#include "cli/subcommand.h"
#include "common/interrupt.h"
#include "common/status_macros.h"
#include "experiment/progress_view.h"
#include "experiment/run_launcher.h"
#include "rundir/run_reader.h"

namespace ponder::cli {
namespace {

// A run directory may be new or empty; anything else would mix two runs.
absl::Status CheckFreshRunDir(const std::string& dir) {
  if (dir.empty()) {
    return absl::InvalidArgumentError(
        "--out must name the run directory to create, e.g. --out=runs/test");
  }
  std::error_code error;
  if (!std::filesystem::exists(dir, error)) return absl::OkStatus();
  if (!std::filesystem::is_directory(dir, error)) {
    return absl::InvalidArgumentError(
        absl::StrCat("--out=", dir, " exists and is not a directory"));
  }
  if (!std::filesystem::is_empty(dir, error)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--out=", dir,
        " exists and is not empty; a run never overwrites another: choose "
        "another --out or delete it"));
  }
  return absl::OkStatus();
}

int RunMain(const std::vector<char*>& args) {
  if (!args.empty()) {
    std::fprintf(stderr, "ponder run: unexpected argument '%s'\n", args[0]);
    return 2;
  }
  absl::StatusOr<ExperimentConfig> config = ExperimentConfigFromFlags();
  absl::Status valid = config.status();
  const std::string out = absl::GetFlag(FLAGS_out);
  if (valid.ok()) valid = CheckFreshRunDir(out);
  if (!valid.ok()) {
    std::fprintf(stderr, "ponder run: %s\n",
                 std::string(valid.message()).c_str());
    return 2;
  }
  InstallInterruptHandler();
  RunLaunchOptions options;
  options.out_dir = out;
  options.config = *config;
  options.rewrite_line = isatty(STDOUT_FILENO) != 0;
  absl::StatusOr<RunOutcome> outcome = LaunchRun(options);
  if (!outcome.ok()) {
    std::fprintf(stderr, "ponder run: %s\n",
                 std::string(outcome.status().message()).c_str());
    return 1;
  }
  absl::StatusOr<RunSummary> summary = ReadRunSummary(out);
  if (!summary.ok()) {
    std::fprintf(stderr, "ponder run: the learner left no summary: %s\n",
                 std::string(summary.status().message()).c_str());
    return outcome->interrupted ? 130 : 1;
  }
  std::printf("%s", FormatRunSummary(*summary).c_str());
  std::printf(
      "run directory: %s (episodes.csv, learner.csv, budget.json, "
      "summary.json, logs/)\n",
      out.c_str());
  return outcome->interrupted ? 130 : 0;
}

}  // namespace

extern const Subcommand kRunCommand = {
    .name = "run",
    .summary = "run one experiment: a learner and actors on this machine",
    .flags = ExperimentFlagNames({"out"}),
    .run = RunMain,
};

}  // namespace ponder::cli
