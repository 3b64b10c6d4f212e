// `ponder sweep`: every (n_mcts, seed) pair as a `ponder run`, resumable,
// then sweep.csv, results.md and the figures (experiment/sweep_runner.h,
// sweep_report.h, figures.h).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/time/time.h"
#include "cli/experiment_flags.h"
#include "cli/flag_values.h"
#include "cli/out_flag.h"
#include "cli/subcommand.h"
#include "common/interrupt.h"
#include "common/status_macros.h"
#include "experiment/figures.h"
#include "experiment/sweep_lock.h"
#include "experiment/sweep_report.h"
#include "experiment/sweep_runner.h"
#include "experiment/sweep_spec.h"

ABSL_FLAG(int, seeds, 3, "Runs per n_mcts, with seeds 1..N.");
ABSL_FLAG(std::string, parallel, "auto",
          "Runs at a time, or auto: every core under a modeled budget (its "
          "runs do not depend on the machine), else 1. More than 1 under a "
          "wall or CPU budget only where it is fair: with --budget_kind=cpu, "
          "or when the cores suffice for every run's learner and actors.");
ABSL_FLAG(std::string, preset, "",
          "One of the paper's experiments: paper-cartpole, paper-mountaincar, "
          "paper-racecar (the paper's full budget on the modeled clock of the "
          "original's costs, its settings, an n_mcts grid and seeds), or "
          "mountaincar-return-greedy (paper-mountaincar with the two changes "
          "that make it learn). A flag given on the command line overrides "
          "the preset.");
ABSL_FLAG(double, budget_scale, 1.0,
          "Multiplies the budget (e.g. 0.1 runs a preset at a tenth of the "
          "paper's budget).");
ABSL_FLAG(bool, plot, true, "Make the figures at the end (ponder plot).");

namespace ponder::cli {
namespace {

std::vector<std::string_view> SweepFlagNames() {
  std::vector<std::string_view> names;
  for (std::string_view name : ExperimentFlagNames()) {
    // The sweep sets every run's seed; its --n_mcts is the grid.
    if (name != "seed") names.push_back(name);
  }
  for (std::string_view name :
       {"out", "seeds", "parallel", "preset", "budget_scale", "plot"}) {
    names.push_back(name);
  }
  return names;
}

struct ValidatedSweep {
  SweepSpec spec;
  ExperimentConfig base;  // every run's configuration but n_mcts and seed
};

// The flags, read once: a preset fills in what the command line did not
// give, the budget is scaled, and the base configuration validated.
absl::StatusOr<ValidatedSweep> ReadSweepFlags() {
  SettingTexts texts = ExperimentFlagTexts();
  std::string grid = texts.at("n_mcts");
  texts.erase("n_mcts");
  int seeds = absl::GetFlag(FLAGS_seeds);
  std::optional<double> preset_budget;
  if (const std::string name = absl::GetFlag(FLAGS_preset); !name.empty()) {
    PONDER_ASSIGN_OR_RETURN(SweepPreset preset, FindPreset(name));
    for (const auto& [flag, text] : preset.settings) {
      if (!FlagGivenOnCommandLine(flag)) texts[flag] = text;
    }
    if (!FlagGivenOnCommandLine("budget")) {
      preset_budget = preset.budget_seconds;
    }
    if (!FlagGivenOnCommandLine("n_mcts")) {
      grid = absl::StrJoin(preset.n_mcts, ",");
    }
    if (!FlagGivenOnCommandLine("seeds")) seeds = preset.seeds;
  }
  PONDER_ASSIGN_OR_RETURN(std::vector<int> n_mcts, ParseNmctsList(grid));
  if (seeds < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("--seeds must be at least 1, got ", seeds));
  }
  const double scale = absl::GetFlag(FLAGS_budget_scale);
  if (!(scale > 0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("--budget_scale must be > 0, got ", scale));
  }
  PONDER_ASSIGN_OR_RETURN(ExperimentConfig base,
                          CheckedExperimentConfig(texts));
  if (preset_budget.has_value()) base.budget_seconds = *preset_budget;
  // Scaled as a duration, which is what the runs' --budget holds.
  base.budget_seconds =
      absl::ToDoubleSeconds(absl::Seconds(base.budget_seconds) * scale);
  PONDER_RETURN_IF_ERROR(base.Validate());
  return ValidatedSweep{SweepSpecFor(base, std::move(n_mcts), seeds), base};
}

// --parallel as a number of runs at a time.
absl::StatusOr<int> ResolveParallel(const std::string& text,
                                    const ExperimentConfig& config) {
  if (text == "auto") {
    return config.budget_kind == BudgetKind::kModeled
               ? static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)))
               : 1;
  }
  int parallel = 0;
  if (!absl::SimpleAtoi(text, &parallel) || parallel < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--parallel must be auto or an integer >= 1, got '", text, "'"));
  }
  return parallel;
}

// Whether --parallel is fair here; the sentence results.md records.
absl::StatusOr<std::string> FairnessNote(int parallel,
                                         const ExperimentConfig& config) {
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  const int processes = config.actors + 1;
  if (config.budget_kind == BudgetKind::kModeled) {
    return absl::StrFormat(
        "Runs went %d at a time under a modeled budget (cost profile %s): "
        "every run is charged what its operations cost under the profile, "
        "so its results do not depend on the machine, its load or the other "
        "runs.",
        parallel, config.cost_profile);
  }
  if (parallel == 1) {
    return std::string(
        "Runs went one at a time, so no two runs of this sweep competed for "
        "the machine.");
  }
  if (config.budget_kind == BudgetKind::kCpu) {
    return absl::StrFormat(
        "Runs went %d at a time under a CPU budget, which charges each run "
        "its own processes' CPU seconds, so sharing the machine's %d cores "
        "does not change what a run can compute.",
        parallel, cores);
  }
  if (static_cast<long>(parallel) * processes <= cores) {
    return absl::StrFormat(
        "Runs went %d at a time under a wall budget: %d runs x %d processes "
        "fit the machine's %d cores.",
        parallel, parallel, processes, cores);
  }
  return absl::InvalidArgumentError(absl::StrFormat(
      "--parallel=%d is unfair under a wall budget: %d runs x %d processes "
      "(learner + %d actors) need %d cores, this machine has %d. Use "
      "--budget_kind=cpu or a smaller --parallel.",
      parallel, parallel, processes, config.actors, parallel * processes,
      cores));
}

// Whether `dir` holds nothing but, perhaps, the lock of a sweep that was
// stopped before it wrote sweep.json.
bool EmptyButLock(const std::string& dir) {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    if (entry.path().filename() != kSweepLockFile) return false;
  }
  return !error;
}

// A new sweep directory, or one this sweep's settings have run in before,
// locked for this process's lifetime.
absl::StatusOr<SweepLock> PrepareSweepDir(const std::string& dir,
                                          const SweepSpec& spec) {
  if (dir.empty()) {
    return absl::InvalidArgumentError(
        "--out must name the sweep directory, e.g. --out=sweeps/cartpole");
  }
  std::error_code error;
  if (std::filesystem::exists(dir, error)) {
    if (!EmptyButLock(dir) && absl::IsNotFound(ReadSweepSpec(dir).status())) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--out=", dir,
          " exists, is not empty and holds no sweep.json: not a sweep "
          "directory; choose another --out"));
    }
  } else {
    std::filesystem::create_directories(dir, error);
    if (error) {
      return absl::InternalError(
          absl::StrCat("cannot create ", dir, ": ", error.message()));
    }
  }
  PONDER_ASSIGN_OR_RETURN(SweepLock lock, SweepLock::Acquire(dir));
  absl::StatusOr<SweepSpec> stored = ReadSweepSpec(dir);
  if (stored.ok()) {
    PONDER_RETURN_IF_ERROR(CheckSameSettings(*stored, spec));
  } else if (!absl::IsNotFound(stored.status())) {
    return stored.status();
  }
  PONDER_RETURN_IF_ERROR(WriteSweepSpec(dir, spec));
  return lock;
}

absl::Status WriteTables(const std::string& dir, const SweepSpec& spec,
                         const std::string& fairness) {
  PONDER_ASSIGN_OR_RETURN(std::vector<RunRecord> runs,
                          CollectFinishedRuns(dir, spec));
  PONDER_RETURN_IF_ERROR(WriteSweepCsv(dir + "/sweep.csv", runs));
  std::vector<std::string> notes = {fairness};
  const int expected = static_cast<int>(spec.Runs().size());
  if (static_cast<int>(runs.size()) < expected) {
    notes.push_back(absl::StrCat("**Incomplete:** ", runs.size(), " of ",
                                 expected,
                                 " runs finished; rerun the same command to "
                                 "finish the rest."));
  }
  return WriteResultsMarkdown(dir + "/results.md", spec,
                              AggregateByBudget(runs), runs, notes);
}

int Fail(const absl::Status& status, int code) {
  std::fprintf(stderr, "ponder sweep: %s\n",
               std::string(status.message()).c_str());
  return code;
}

int SweepMain(const std::vector<char*>& args) {
  if (!args.empty()) {
    std::fprintf(stderr, "ponder sweep: unexpected argument '%s'\n", args[0]);
    return 2;
  }
  absl::StatusOr<ValidatedSweep> sweep = ReadSweepFlags();
  if (!sweep.ok()) return Fail(sweep.status(), 2);
  absl::StatusOr<int> parallel =
      ResolveParallel(absl::GetFlag(FLAGS_parallel), sweep->base);
  if (!parallel.ok()) return Fail(parallel.status(), 2);
  absl::StatusOr<std::string> fairness = FairnessNote(*parallel, sweep->base);
  if (!fairness.ok()) return Fail(fairness.status(), 2);
  const std::string dir = absl::GetFlag(FLAGS_out);
  // Held until this process ends: one sweep at a time in a directory.
  absl::StatusOr<SweepLock> lock = PrepareSweepDir(dir, sweep->spec);
  if (!lock.ok()) return Fail(lock.status(), 2);
  std::printf("%s\n", fairness->c_str());

  InstallInterruptHandler();
  SweepRunnerOptions options;
  options.out_dir = dir;
  options.base = sweep->base;
  options.spec = sweep->spec;
  options.parallel = *parallel;
  // A run takes about its budget plus start-up and reporting (a CPU budget
  // too: in the sync schedule one process computes at a time); a modeled
  // run's real length has no such guess. Measured durations replace this
  // as runs finish.
  options.expected_run_s = sweep->base.budget_kind == BudgetKind::kModeled
                               ? 30.0
                               : sweep->base.budget_seconds + 3.0;
  options.rewrite_line = isatty(STDOUT_FILENO) != 0;
  absl::StatusOr<SweepRunnerReport> report = RunSweep(options);
  if (!report.ok()) return Fail(report.status(), 1);
  if (absl::Status written = WriteTables(dir, sweep->spec, *fairness);
      !written.ok()) {
    return Fail(written, 1);
  }
  std::printf("results: %s/results.md, %s/sweep.csv\n", dir.c_str(),
              dir.c_str());
  if (report->interrupted) return 130;
  if (absl::GetFlag(FLAGS_plot)) {
    absl::StatusOr<std::vector<std::string>> figures =
        MakeFigures(dir, FigureOptions());
    if (!figures.ok()) return Fail(figures.status(), 1);
    std::printf("figures: %s/figures/ (%zu files)\n", dir.c_str(),
                figures->size());
  }
  if (!report->failures.empty()) {
    return Fail(absl::InternalError(absl::StrCat(
                    report->failures.size(),
                    " run(s) failed; rerun the same command to redo them")),
                1);
  }
  return 0;
}

}  // namespace

extern const Subcommand kSweepCommand = {
    .name = "sweep",
    .summary = "run an (n_mcts x seeds) grid of experiments and aggregate it",
    .flags = SweepFlagNames(),
    .run = SweepMain,
};

}  // namespace ponder::cli
