// `ponder diagnose`: plays an ended run's network as `ponder eval` does with
// the run's search and holds each real step against a long reference search
// from the same state (agent/run_diagnosis.h); writes a row per step and
// prints the summary by episode step (agent/diagnosis_files.h).
//
//   ponder diagnose --run=runs/cp8                  # runs/cp8/diagnostics.csv
//   ponder diagnose --run=runs/cp8 --checkpoint=t250 --episodes=10
//     --reference_traces=2048 --out=diag/cp8-t250.csv  # (one line)
//
// Exits 0 when the diagnosis was written, 2 for bad flags, 1 otherwise (not
// a run directory, a run not ended, no such checkpoint, an unwritable
// --out, ...).
#include <cstdio>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "agent/diagnosis_files.h"
#include "agent/run_diagnosis.h"
#include "cli/own_flags.h"
#include "cli/subcommand.h"
#include "rundir/run_directory.h"

ABSL_FLAG(int, reference_traces, 512,
          "Traces of the reference search `ponder diagnose` runs from every "
          "real step's state (a fresh tree, the fixed rule), >= 1.");

namespace ponder::cli {
namespace {

int Fail(const absl::Status& status, int code) {
  std::fprintf(stderr, "ponder diagnose: %s\n",
               std::string(status.message()).c_str());
  return code;
}

int DiagnoseMain(const std::vector<char*>& args) {
  if (!args.empty()) {
    return Fail(absl::InvalidArgumentError(
                    absl::StrCat("unexpected argument '", args[0], "'")),
                2);
  }
  DiagnosisOptions options;
  options.run_dir = OwnFlagValue("run");
  options.checkpoint = OwnFlagValue("checkpoint");
  options.reference_traces = absl::GetFlag(FLAGS_reference_traces);
  if (options.run_dir.empty()) {
    return Fail(absl::InvalidArgumentError(
                    "--run must name a run directory, e.g. --run=runs/cp8"),
                2);
  }
  const std::string episodes = OwnFlagValue("episodes");
  if (!absl::SimpleAtoi(episodes, &options.episodes) || options.episodes < 1) {
    return Fail(
        absl::InvalidArgumentError(absl::StrCat(
            "--episodes must be an integer >= 1, got '", episodes, "'")),
        2);
  }
  if (options.reference_traces < 1) {
    return Fail(
        absl::InvalidArgumentError(absl::StrCat(
            "--reference_traces must be >= 1, got ", options.reference_traces)),
        2);
  }
  std::string out = OwnFlagValue("out");
  if (out.empty()) out = RunDirectory(options.run_dir).diagnostics_csv();

  absl::StatusOr<RunDiagnosis> diagnosis = DiagnoseRun(options);
  if (!diagnosis.ok()) return Fail(diagnosis.status(), 1);
  std::fputs(DiagnosisSummary(*diagnosis).c_str(), stdout);
  absl::StatusOr<std::vector<std::string>> files =
      WriteDiagnosisFiles(*diagnosis, out);
  if (!files.ok()) return Fail(files.status(), 1);
  for (const std::string& file : *files) {
    std::printf("wrote %s\n", file.c_str());
  }
  return 0;
}

}  // namespace

// `ponder eval` defines --run, --checkpoint and --episodes and every
// writing command --out (a folder): these are diagnose's own.
extern const Subcommand kDiagnoseCommand = {
    .name = "diagnose",
    .summary =
        "hold each step of an ended run's search against a long "
        "reference search, into diagnostics.csv",
    .flags = {"reference_traces"},
    .run = DiagnoseMain,
    .own_flags =
        {{.name = "run",
          .help = "The run directory whose network and planning rule are "
                  "diagnosed (it must have ended).",
          .default_value = ""},
         {.name = "checkpoint",
          .help = "The network: final (checkpoint.bin) or an intermediate "
                  "checkpoint, t<SECONDS> as in its checkpoints/ folder.",
          .default_value = "final"},
         {.name = "episodes",
          .help = "Episodes to play, those `ponder eval` plays first, >= 1.",
          .default_value = "5"},
         {.name = "out",
          .help = "The CSV written, one row per real step (empty: "
                  "diagnostics.csv in the run directory); the summary goes "
                  "beside it with .md for .csv.",
          .default_value = ""}},
};

}  // namespace ponder::cli
