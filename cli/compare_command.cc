// `ponder compare --out=DIR SWEEP_DIR...`: one table of paired statistics
// over the finished runs of several sweep directories
// (experiment/sweep_comparison.h), written into DIR as a sweep's own tables
// (results.md, sweep.csv) beside compare.json, which names the sweeps.
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "cli/out_flag.h"
#include "cli/subcommand.h"
#include "cli/sweep_command.h"
#include "common/file_util.h"
#include "common/json.h"
#include "common/status_macros.h"
#include "experiment/sweep_comparison.h"
#include "sweepdir/sweep_directory.h"

namespace ponder::cli {
namespace {

namespace fs = std::filesystem;

int Fail(const absl::Status& status, int code) {
  std::fprintf(stderr, "ponder compare: %s\n",
               std::string(status.message()).c_str());
  return code;
}

absl::Status WriteComparison(const std::string& out,
                             const std::vector<std::string>& sweeps,
                             const SweepComparison& comparison) {
  std::error_code error;
  fs::create_directories(out, error);
  if (error) {
    return absl::InternalError(
        absl::StrCat("cannot create --out=", out, ": ", error.message()));
  }
  const Json sources = {{"sweeps", sweeps}};
  PONDER_RETURN_IF_ERROR(WriteFileAtomically(
      SweepDirectory(out).compare_sources(), DumpJson(sources) + "\n"));
  return WriteRunTables(out, comparison.spec, comparison.runs,
                        comparison.notes);
}

int CompareMain(const std::vector<char*>& args) {
  const std::vector<std::string> sweeps(args.begin(), args.end());
  if (sweeps.empty()) {
    std::fprintf(stderr,
                 "usage: ponder compare --out=DIR SWEEP_DIR [SWEEP_DIR ...]\n");
    return 2;
  }
  const std::string out = absl::GetFlag(FLAGS_out);
  if (absl::Status checked = CheckComparisonOut(out, sweeps); !checked.ok()) {
    return Fail(checked, 2);
  }
  absl::StatusOr<SweepComparison> comparison = CombineSweeps(sweeps, out);
  if (!comparison.ok()) return Fail(comparison.status(), 2);
  if (!comparison->unfinished.empty()) {
    std::fprintf(stderr, "ponder compare: %s\n",
                 comparison->unfinished.c_str());
  }
  if (absl::Status written = WriteComparison(out, sweeps, *comparison);
      !written.ok()) {
    return Fail(written, 1);
  }
  return 0;
}

}  // namespace

extern const Subcommand kCompareCommand = {
    .name = "compare",
    .summary =
        "one table of paired statistics over several sweep directories' "
        "finished runs (the settings that differ become axes)",
    .flags = {"out"},
    .run = CompareMain,
};

}  // namespace ponder::cli
