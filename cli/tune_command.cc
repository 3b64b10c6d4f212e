// `ponder tune`: the best n_mcts of one planning rule for an environment and
// cost profile, with few runs (experiment/tuner.h decides which), run by the
// sweep's runner in an ordinary sweep directory; prints the table and the
// recommendation with its interval. Takes the sweep's settings, presets and
// --parallel (cli/sweep_command.h); rerunning it resumes.
#include <cstdio>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "absl/flags/declare.h"
#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "cli/flag_values.h"
#include "cli/out_flag.h"
#include "cli/subcommand.h"
#include "cli/sweep_command.h"
#include "common/interrupt.h"
#include "experiment/sweep_report.h"
#include "experiment/tuner.h"
#include "sweepdir/sweep_config_file.h"

ABSL_FLAG(int, first_seeds, 5,
          "ponder tune: seeds of each new n_mcts (seeds 1..N); at least 2.");
ABSL_FLAG(int, max_seeds, 10,
          "ponder tune: seeds an n_mcts gets at most, doubling from "
          "--first_seeds while it cannot be told apart from the best.");
ABSL_FLAG(int, max_runs, 80, "ponder tune: runs in all, at most.");
ABSL_DECLARE_FLAG(std::string, parallel);

namespace ponder::cli {
namespace {

int Fail(const absl::Status& status, int code) {
  std::fprintf(stderr, "ponder tune: %s\n",
               std::string(status.message()).c_str());
  return code;
}

// From `low` up by factors of 4, and `high`: a preset's grid, coarsely.
std::vector<int> CoarseGrid(int low, int high) {
  std::vector<int> grid;
  for (int n = low; n < high; n *= 4) grid.push_back(n);
  grid.push_back(high);
  return grid;
}

// --n_mcts as given, else the preset's grid coarsely, else 1..256 by 4.
std::vector<int> FirstGrid(const SweepConfig& spec) {
  if (FlagGivenOnCommandLine("n_mcts")) return spec.n_mcts;
  if (!FlagValue("preset").empty()) {
    return CoarseGrid(spec.n_mcts.front(), spec.n_mcts.back());
  }
  return TuneSettings().coarse_grid;
}

int TuneMain(const std::vector<char*>& args) {
  if (!args.empty()) {
    std::fprintf(stderr, "ponder tune: unexpected argument '%s'\n", args[0]);
    return 2;
  }
  absl::StatusOr<ValidatedSweep> sweep = ReadSweepFlags();
  if (!sweep.ok()) return Fail(sweep.status(), 2);
  if (sweep->spec.planning.size() != 1) {
    return Fail(absl::InvalidArgumentError(absl::StrCat(
                    "--planning=", absl::StrJoin(sweep->spec.planning, ","),
                    ": tune one rule at a time")),
                2);
  }
  absl::StatusOr<Tuner> tuner =
      Tuner::Make({.planning = sweep->spec.planning.front(),
                   .coarse_grid = FirstGrid(sweep->spec),
                   .first_seeds = absl::GetFlag(FLAGS_first_seeds),
                   .max_seeds = absl::GetFlag(FLAGS_max_seeds),
                   .max_runs = absl::GetFlag(FLAGS_max_runs)});
  if (!tuner.ok()) return Fail(tuner.status(), 2);
  absl::StatusOr<int> parallel =
      ResolveParallel(absl::GetFlag(FLAGS_parallel), sweep->base);
  if (!parallel.ok()) return Fail(parallel.status(), 2);
  absl::StatusOr<std::string> fairness = FairnessNote(*parallel, sweep->base);
  if (!fairness.ok()) return Fail(fairness.status(), 2);
  const std::string dir = absl::GetFlag(FLAGS_out);
  SweepConfig& spec = sweep->spec;
  spec.n_mcts = tuner->Grid();
  spec.seeds = tuner->MostSeeds();
  // Held until this process ends: one sweep or tune at a time in `dir`.
  absl::StatusOr<SweepLock> lock = PrepareSweepDir(dir, spec);
  if (!lock.ok()) return Fail(lock.status(), 2);
  std::printf("%s\n", fairness->c_str());

  InstallInterruptHandler();
  SweepRunnerOptions options = RunnerOptions(dir, *sweep, *parallel);
  bool stopped_early = false;
  bool interrupted = false;
  while (true) {
    std::printf("ponder tune: %s\n", tuner->Rounds().back().c_str());
    spec.n_mcts = tuner->Grid();
    spec.seeds = tuner->MostSeeds();
    if (absl::Status written = WriteSweepConfig(dir, spec); !written.ok()) {
      return Fail(written, 1);
    }
    options.runs = tuner->Runs();
    absl::StatusOr<SweepRunnerReport> report = RunSweep(options);
    if (!report.ok()) return Fail(report.status(), 1);
    if (report->interrupted || !report->failures.empty()) {
      stopped_early = true;
      interrupted = report->interrupted;
      break;
    }
    absl::StatusOr<std::vector<RunRecord>> finished =
        CollectFinishedRuns(dir, options.runs);
    if (!finished.ok()) return Fail(finished.status(), 1);
    if (!tuner->Advance(*finished)) break;
  }
  std::vector<std::string> notes = {
      *fairness,
      absl::StrCat(
          "Chosen by `ponder tune` (experiment/tuner.h): a coarse grid, then "
          "more seeds only for the budgets that could not be told apart from "
          "the best at 95% and new grid points beside the best, up to ",
          absl::GetFlag(FLAGS_max_seeds), " seeds per budget and ",
          absl::GetFlag(FLAGS_max_runs),
          " runs; the budgets' seeds differ, so the runs column counts "
          "them.")};
  for (const std::string& round : tuner->Rounds()) notes.push_back(round);
  if (!stopped_early) notes.push_back(tuner->StopReason());
  if (absl::Status written =
          WriteTables(dir, spec, options.runs, std::move(notes),
                      "rerun the same command to continue the tune.");
      !written.ok()) {
    return Fail(written, 1);
  }
  if (stopped_early) {
    return interrupted
               ? 130
               : Fail(absl::InternalError(
                          "some runs failed; rerun the same command to redo "
                          "them and continue"),
                      1);
  }
  std::printf("ponder tune: %zu runs in %zu rounds. %s\n", options.runs.size(),
              tuner->Rounds().size(), tuner->StopReason().c_str());
  if (absl::Status figures = WriteSweepFigures(dir); !figures.ok()) {
    return Fail(figures, 1);
  }
  return 0;
}

}  // namespace

extern const Subcommand kTuneCommand = {
    .name = "tune",
    .summary =
        "find the best n_mcts of one planning rule with few runs (a coarse "
        "grid, then racing and refinement around the best) and recommend "
        "it with its interval",
    .flags = SweepFlagNames({"first_seeds", "max_seeds", "max_runs"}),
    .run = TuneMain,
};

}  // namespace ponder::cli
