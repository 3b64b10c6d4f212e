// `ponder sweep`: every run of the grid (axes x rules x n_mcts x seeds) as a
// `ponder run`, resumable, then sweep.csv, results.md (its table and
// recommendation printed too) and the figures (experiment/sweep_runner.h,
// sweep_report.h, figures.h; the sweep directory's names and files are
// sweepdir/'s). Or one part of that: --only_index=I does run I of the grid
// alone (one Kubernetes pod of --emit=k8s, experiment/sweep_manifests.h, or
// one Slurm array task of --emit=slurm, experiment/slurm_scripts.h),
// --aggregate=DIR only the tables and figures of the runs DIR holds,
// --unfinished=DIR lists the indexes still to run.
#include "cli/sweep_command.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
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
#include "budget/budget_meter.h"
#include "cli/emit_flag.h"
#include "cli/experiment_flags.h"
#include "cli/flag_values.h"
#include "cli/out_flag.h"
#include "cli/slurm_flags.h"
#include "cli/subcommand.h"
#include "cli/watch_flags.h"
#include "common/interrupt.h"
#include "common/status_macros.h"
#include "experiment/figures.h"
#include "experiment/slurm_scripts.h"
#include "experiment/sweep_config.h"
#include "experiment/sweep_manifests.h"
#include "experiment/sweep_presets.h"
#include "experiment/sweep_report.h"
#include "experiment/sweep_runner.h"
#include "sweepdir/recommendation.h"
#include "sweepdir/sweep_config_file.h"
#include "sweepdir/sweep_directory.h"
#include "sweepdir/sweep_lock.h"
#include "sweepdir/sweep_tables.h"

ABSL_FLAG(std::string, seeds, "3",
          "The seeds of every (rule, n_mcts): N (seeds 1..N), A-B, or a "
          "list (1,3,7). A sweep grows in place: finished runs are kept, so "
          "--seeds=6 (or 1-6) after --seeds=3 runs seeds 4-6 alone.");
ABSL_FLAG(std::string, grid, "",
          "SETTING=v1,v2,...: one more axis of the grid, any experiment flag "
          "but n_mcts, seed and planning (e.g. --grid=learning_rate=0.01,"
          "0.001), crossed with the rest; repeat the flag for more axes. The "
          "tables and figures have one curve per combination.");
ABSL_FLAG(std::string, rule_n_mcts, "",
          "RULE=n1,n2,...: the n_mcts list of one rule of --planning, "
          "instead of --n_mcts (e.g. --planning=fixed,kl --rule_n_mcts=kl=8); "
          "repeat the flag for more rules.");
ABSL_FLAG(std::string, unfinished, "",
          "A sweep directory: print the grid indexes of its runs not yet "
          "finished, as Slurm's --array takes them (0-3,7; nothing if none), "
          "and run nothing.");
ABSL_FLAG(std::string, parallel, "auto",
          "Runs at a time, or auto: every core under a modeled budget (its "
          "runs do not depend on the machine), else 1. More than 1 under a "
          "wall or CPU budget only where it is fair: with --budget_kind=cpu, "
          "or when the cores suffice for every run's learner and actors. "
          "With --emit=k8s: pods at a time (auto: every run at once); with "
          "--emit=slurm: array tasks at a time (auto: no limit).");
ABSL_FLAG(std::string, only_index, "",
          "Do run I of the grid alone and write no tables (e.g. one pod of "
          "--emit=k8s, one array task of --emit=slurm); `env` reads I from "
          "JOB_COMPLETION_INDEX or else SLURM_ARRAY_TASK_ID. Grid order, "
          "from 0: the --grid combinations (axes by name, the first "
          "slowest), then the rules as --planning lists them, then n_mcts "
          "ascending, then seed (the rule paper: one run per seed). Safe "
          "beside other indexes in the same --out; sweep.json must hold the "
          "same grid.");
ABSL_FLAG(std::string, aggregate, "",
          "A sweep directory: run nothing, write its results.md, sweep.csv "
          "and figures from the finished runs. Fails naming the unfinished "
          "runs unless --allow_missing. Other sweep flags are ignored: "
          "sweep.json says what the sweep is.");
ABSL_FLAG(bool, allow_missing, false,
          "--aggregate: aggregate the finished runs even if some are "
          "missing (named on stderr, noted in results.md), exit 0.");
ABSL_FLAG(std::string, preset, "",
          "One of the paper's experiments: paper-cartpole, paper-mountaincar, "
          "paper-racecar (the paper's full budget on the modeled clock of the "
          "original's costs, its settings, an n_mcts grid and seeds), or "
          "mountaincar-return-greedy (paper-mountaincar with the two changes "
          "that make it learn), or acrobot (the paper's method and clock on "
          "Acrobot-v1, which the paper never ran: 1500 s, a fine grid, 5 "
          "seeds). A flag given on the command line overrides the preset.");
ABSL_FLAG(double, budget_scale, 1.0,
          "Multiplies the budget (e.g. 0.1 runs a preset at a tenth of the "
          "paper's budget).");
ABSL_FLAG(bool, plot, true, "Make the figures at the end (ponder plot).");

namespace ponder::cli {

std::vector<std::string_view> SweepFlagNames(
    std::initializer_list<std::string_view> extra) {
  std::vector<std::string_view> names;
  for (std::string_view name : ExperimentFlagNames()) {
    // The sweep sets every run's seed; its --n_mcts is the grid.
    if (name != "seed") names.push_back(name);
  }
  for (std::string_view name :
       {"out", "parallel", "preset", "budget_scale", "plot"}) {
    names.push_back(name);
  }
  names.insert(names.end(), extra.begin(), extra.end());
  return names;
}

absl::StatusOr<ValidatedSweep> ReadSweepFlags() {
  SettingTexts texts = ExperimentFlagTexts();
  std::string grid = texts.at("n_mcts");
  texts.erase("n_mcts");
  // The run setting --planning (absent from a binary without rules) is the
  // sweep's list of rules, as --n_mcts is its grid.
  std::string rules = kFixedPlanning;
  if (auto planning = texts.find("planning"); planning != texts.end()) {
    if (!planning->second.empty()) rules = planning->second;
    texts.erase(planning);
  }
  std::string seeds = absl::GetFlag(FLAGS_seeds);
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
    if (!FlagGivenOnCommandLine("seeds")) seeds = absl::StrCat(preset.seeds);
  }
  SweepConfig spec;
  PONDER_ASSIGN_OR_RETURN(spec.n_mcts, ParseNmctsList(grid));
  PONDER_ASSIGN_OR_RETURN(spec.seeds, ParseSeeds(seeds));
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
  PONDER_ASSIGN_OR_RETURN(spec.planning, ParsePlanningList(rules));
  PONDER_ASSIGN_OR_RETURN(
      spec.rule_n_mcts,
      ParseRuleNmcts(FlagValues("rule_n_mcts"), spec.planning));
  PONDER_ASSIGN_OR_RETURN(spec.grid, ParseGridAxes(FlagValues("grid"), base));
  for (const auto& [name, values] : spec.grid) {
    if (FlagGivenOnCommandLine(name)) {
      return absl::InvalidArgumentError(
          absl::StrCat("--", name, " and --grid=", name,
                       "=... both set it: give its values in --grid alone"));
    }
  }
  spec = SweepConfigFor(base, std::move(spec));
  // Every rule and n_mcts in every combination checked now, not when its
  // first run starts (the seed changes nothing a check sees).
  for (const SweepRun& run : spec.Runs()) {
    if (run.seed != spec.seeds.front()) continue;
    PONDER_ASSIGN_OR_RETURN(ExperimentConfig config, run.ConfigFrom(base));
    PONDER_ASSIGN_OR_RETURN(config,
                            CheckedExperimentConfig(ToSettingTexts(config)));
    PONDER_RETURN_IF_ERROR(config.Validate());
  }
  return ValidatedSweep{std::move(spec), base};
}

std::unique_ptr<BudgetMeter> RunsBudget(const ExperimentConfig& config) {
  return BudgetMeter::Make(config.budget_kind, config.budget_seconds,
                           /*clock=*/nullptr);
}

absl::StatusOr<int> ResolveParallel(const std::string& text,
                                    const ExperimentConfig& config) {
  if (text == "auto") {
    return RunsBudget(config)->ChargesMachineTime()
               ? 1
               : static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  }
  int parallel = 0;
  if (!absl::SimpleAtoi(text, &parallel) || parallel < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--parallel must be auto or an integer >= 1, got '", text, "'"));
  }
  return parallel;
}

absl::StatusOr<std::string> FairnessNote(int parallel,
                                         const ExperimentConfig& config) {
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  const int processes = config.actors + 1;
  const std::unique_ptr<BudgetMeter> budget = RunsBudget(config);
  if (!budget->ChargesMachineTime()) {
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
  if (!budget->ChargesOthersLoad()) {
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

namespace {

// Whether `dir` holds nothing but what sweeps that have not yet written
// their spec leave.
bool EmptyButLocks(const std::string& dir) {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    if (!SweepDirectory::LeftBeforeSpec(entry.path().filename().string())) {
      return false;
    }
  }
  return !error;
}

// `dir` made if new; an error if it holds something that is no sweep.
absl::Status MakeSweepDir(const std::string& dir) {
  if (dir.empty()) {
    return absl::InvalidArgumentError(
        "--out must name the sweep directory, e.g. --out=sweeps/cartpole");
  }
  std::error_code error;
  if (std::filesystem::exists(dir, error)) {
    if (!EmptyButLocks(dir) &&
        absl::IsNotFound(ReadSweepConfig(dir).status())) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--out=", dir, " exists, is not empty and holds no ",
          kSweepConfigFile, ": not a sweep directory; choose another --out"));
    }
    return absl::OkStatus();
  }
  std::filesystem::create_directories(dir, error);
  if (error) {
    return absl::InternalError(
        absl::StrCat("cannot create ", dir, ": ", error.message()));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<SweepLock> PrepareSweepDir(const std::string& dir,
                                          const SweepConfig& spec) {
  PONDER_RETURN_IF_ERROR(MakeSweepDir(dir));
  PONDER_ASSIGN_OR_RETURN(SweepLock lock, SweepLock::Acquire(dir));
  absl::StatusOr<SweepConfig> stored = ReadSweepConfig(dir);
  if (stored.ok()) {
    PONDER_RETURN_IF_ERROR(CheckSameSettings(*stored, spec));
  } else if (!absl::IsNotFound(stored.status())) {
    return stored.status();
  }
  PONDER_RETURN_IF_ERROR(WriteSweepConfig(dir, spec));
  return lock;
}

namespace {

// The same as PrepareSweepDir for run `run` of the grid alone: other runs
// may be under way in `dir`, so its spec is written only if absent and must
// hold this grid.
absl::StatusOr<SweepLock> PrepareRunDir(const std::string& dir,
                                        const SweepConfig& spec,
                                        const SweepRun& run) {
  PONDER_RETURN_IF_ERROR(MakeSweepDir(dir));
  PONDER_ASSIGN_OR_RETURN(SweepLock lock,
                          SweepLock::AcquireRun(dir, run.Name()));
  PONDER_ASSIGN_OR_RETURN(bool written, WriteSweepConfigIfAbsent(dir, spec));
  if (!written) {
    PONDER_ASSIGN_OR_RETURN(SweepConfig stored, ReadSweepConfig(dir));
    PONDER_RETURN_IF_ERROR(CheckSameSettings(stored, spec));
    PONDER_RETURN_IF_ERROR(CheckSameGrid(stored, spec));
  }
  return lock;
}

}  // namespace

SweepRunnerOptions RunnerOptions(const std::string& dir,
                                 const ValidatedSweep& sweep, int parallel) {
  SweepRunnerOptions options;
  options.out_dir = dir;
  options.base = sweep.base;
  options.runs = sweep.spec.Runs();
  options.parallel = parallel;
  // A run takes about its budget plus start-up and reporting (a CPU budget
  // too: in the sync schedule one process computes at a time); a modeled
  // run's real length has no such guess. Measured durations replace this
  // as runs finish.
  options.expected_run_s = RunsBudget(sweep.base)->ChargesMachineTime()
                               ? sweep.base.budget_seconds + 3.0
                               : 30.0;
  options.rewrite_line = isatty(STDOUT_FILENO) != 0;
  return options;
}

absl::Status WriteTables(const std::string& dir, const SweepConfig& spec,
                         const std::vector<SweepRun>& grid,
                         std::vector<std::string> notes,
                         const std::string& finish_hint) {
  PONDER_ASSIGN_OR_RETURN(std::vector<RunRecord> runs,
                          CollectFinishedRuns(dir, grid));
  if (runs.size() < grid.size()) {
    notes.push_back(absl::StrCat("**Incomplete:** ", runs.size(), " of ",
                                 grid.size(), " runs finished; ", finish_hint));
  }
  return WriteRunTables(dir, spec, runs, notes);
}

absl::Status WriteRunTables(const std::string& dir, const SweepConfig& spec,
                            const std::vector<RunRecord>& runs,
                            const std::vector<std::string>& notes) {
  const std::vector<BudgetRow> rows = AggregateByBudget(runs);
  PONDER_RETURN_IF_ERROR(WriteSweepCsv(dir, runs, rows));
  PONDER_RETURN_IF_ERROR(WriteResultsMarkdown(dir, spec, rows, runs, notes));
  const SweepDirectory sweep(dir);
  std::printf("\n%s\n%s\n\nresults: %s, %s\n", ResultsTable(rows).c_str(),
              Recommendation(rows).c_str(), sweep.results().c_str(),
              sweep.sweep_csv().c_str());
  return absl::OkStatus();
}

absl::Status WriteSweepFigures(const std::string& dir) {
  if (!absl::GetFlag(FLAGS_plot)) return absl::OkStatus();
  PONDER_ASSIGN_OR_RETURN(std::vector<std::string> figures,
                          MakeFigures(dir, FigureOptions()));
  std::printf("figures: %s/ (%zu files)\n",
              SweepDirectory(dir).figures().c_str(), figures.size());
  return absl::OkStatus();
}

namespace {

int Fail(const absl::Status& status, int code) {
  std::fprintf(stderr, "ponder sweep: %s\n",
               std::string(status.message()).c_str());
  return code;
}

// The figures unless --noplot: 0, or the exit code of a failure.
int WriteFigures(const std::string& dir) {
  absl::Status written = WriteSweepFigures(dir);
  return written.ok() ? 0 : Fail(written, 1);
}

// --only_index as an index of `runs`: the flag's number, or with `env` the
// scheduler's: a Kubernetes Indexed Job's JOB_COMPLETION_INDEX, else a
// Slurm array's SLURM_ARRAY_TASK_ID.
absl::StatusOr<size_t> ResolveIndex(const std::string& text, size_t runs) {
  std::string index_text = text;
  if (text == "env") {
    const char* env = std::getenv("JOB_COMPLETION_INDEX");
    if (env == nullptr) env = std::getenv("SLURM_ARRAY_TASK_ID");
    if (env == nullptr) {
      return absl::InvalidArgumentError(
          "--only_index=env but neither JOB_COMPLETION_INDEX (a pod of an "
          "Indexed Job has it) nor SLURM_ARRAY_TASK_ID (a task of a Slurm "
          "job array has it) is set");
    }
    index_text = env;
  }
  size_t index = 0;
  if (!absl::SimpleAtoi(index_text, &index) || index >= runs) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--only_index must be env or an index of the grid's ", runs,
        " runs (0..", runs - 1, "), got '", index_text, "'"));
  }
  return index;
}

// --only_index: run `index` of the grid, nothing else.
int RunOneIndex(const std::string& dir, const ValidatedSweep& sweep,
                size_t index) {
  const std::vector<SweepRun> runs = sweep.spec.Runs();
  const SweepRun& run = runs[index];
  // Held until this process ends: the run is this process's alone.
  absl::StatusOr<SweepLock> lock = PrepareRunDir(dir, sweep.spec, run);
  if (!lock.ok()) return Fail(lock.status(), 2);
  std::printf("run %zu of the grid's %zu: %s\n", index, runs.size(),
              run.Name().c_str());
  InstallInterruptHandler();
  SweepRunnerOptions options;
  options.out_dir = dir;
  options.base = sweep.base;
  options.runs = {run};
  absl::StatusOr<SweepRunnerReport> report = RunSweep(options);
  if (!report.ok()) return Fail(report.status(), 1);
  if (report->interrupted) return 130;
  if (!report->failures.empty()) {
    return Fail(absl::InternalError(absl::StrCat(
                    run.Name(), " failed; run this index again to redo it")),
                1);
  }
  return 0;
}

// --parallel for the emitted jobs: a number, or `auto_value` for auto.
absl::StatusOr<int> EmittedParallel(int auto_value) {
  const std::string text = absl::GetFlag(FLAGS_parallel);
  if (text == "auto") return auto_value;
  int parallel = 0;
  if (!absl::SimpleAtoi(text, &parallel) || parallel < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--parallel must be auto or an integer >= 1, got '", text, "'"));
  }
  return parallel;
}

// --emit=k8s: the spec and the manifests in `dir`, nothing run.
int EmitManifests(const std::string& dir, const ValidatedSweep& sweep) {
  const size_t runs = sweep.spec.Runs().size();
  SweepManifestOptions options;
  options.spec = sweep.spec;
  options.cpus_per_run = sweep.base.actors + 1;
  absl::StatusOr<int> parallel = EmittedParallel(static_cast<int>(runs));
  if (!parallel.ok()) return Fail(parallel.status(), 2);
  options.parallelism = *parallel;
  absl::StatusOr<SweepLock> lock = PrepareSweepDir(dir, sweep.spec);
  if (!lock.ok()) return Fail(lock.status(), 2);
  if (absl::Status written = WriteSweepManifests(dir, options); !written.ok()) {
    return Fail(written, 1);
  }
  std::printf(
      "%s: %s and the manifests of %zu runs, %d pods at a time\n"
      "run:       kubectl apply -k %s\n"
      "then:      kubectl wait --for=condition=complete --timeout=24h "
      "job/sweep\n"
      "aggregate: kubectl apply -k %s\n",
      dir.c_str(), kSweepConfigFile, runs, options.parallelism, dir.c_str(),
      SweepDirectory(dir).aggregate().c_str());
  return 0;
}

// --emit=slurm: the spec and the Slurm scripts in `dir`, nothing run.
int EmitSlurmScripts(const std::string& dir, const ValidatedSweep& sweep) {
  SweepSlurmOptions options;
  options.spec = sweep.spec;
  options.plot = absl::GetFlag(FLAGS_plot);
  absl::StatusOr<int> throttle = EmittedParallel(0);
  if (!throttle.ok()) return Fail(throttle.status(), 2);
  options.throttle = *throttle;
  absl::StatusOr<SlurmJobOptions> job =
      SlurmJobFromFlags(/*default_cpus=*/sweep.base.actors + 1);
  if (!job.ok()) return Fail(job.status(), 2);
  options.job = *std::move(job);
  absl::StatusOr<SweepLock> lock = PrepareSweepDir(dir, sweep.spec);
  if (!lock.ok()) return Fail(lock.status(), 2);
  options.sweep_dir =
      std::filesystem::absolute(dir).lexically_normal().string();
  if (absl::Status written = WriteSweepSlurmScripts(options); !written.ok()) {
    return Fail(written, absl::IsInvalidArgument(written) ? 2 : 1);
  }
  const SweepDirectory sweep_dir(options.sweep_dir);
  const std::string at_a_time =
      options.throttle > 0
          ? absl::StrCat(", ", options.throttle, " tasks at a time")
          : "";
  std::printf(
      "%s: %s and the Slurm scripts of %zu runs%s\n"
      "submit:    %s   (the runs not yet finished, then the aggregation)\n"
      "watch:     squeue --me\n"
      "results:   %s, %s\n",
      dir.c_str(), kSweepConfigFile, sweep.spec.Runs().size(),
      at_a_time.c_str(), sweep_dir.slurm_submit().c_str(),
      sweep_dir.results().c_str(), sweep_dir.sweep_csv().c_str());
  return 0;
}

// --unfinished: the indexes of `dir`'s runs still to run, as --array takes
// them.
int PrintUnfinished(const std::string& dir) {
  absl::StatusOr<SweepConfig> spec = ReadSweepConfig(dir);
  if (!spec.ok()) return Fail(spec.status(), 2);
  std::printf("%s\n", SlurmArrayIndexes(UnfinishedIndexes(dir, *spec)).c_str());
  return 0;
}

// --aggregate: the tables and figures of the runs `dir` holds.
int Aggregate(const std::string& dir) {
  absl::StatusOr<SweepConfig> spec = ReadSweepConfig(dir);
  if (absl::IsNotFound(spec.status())) {
    return Fail(absl::NotFoundError(absl::StrCat("--aggregate=", dir,
                                                 " holds no ", kSweepConfigFile,
                                                 ": not a sweep directory")),
                2);
  }
  if (!spec.ok()) return Fail(spec.status(), 2);
  const std::vector<std::string> unfinished = UnfinishedRuns(dir, *spec);
  const bool allow_missing = absl::GetFlag(FLAGS_allow_missing);
  if (!unfinished.empty()) {
    const std::string message =
        absl::StrCat(unfinished.size(), " of ", spec->Runs().size(),
                     " runs are missing or unfinished (index name): ",
                     absl::StrJoin(unfinished, ", "));
    if (!allow_missing) {
      return Fail(absl::FailedPreconditionError(absl::StrCat(
                      message,
                      "; run those indexes, or aggregate what exists with "
                      "--allow_missing")),
                  1);
    }
    std::fprintf(stderr, "ponder sweep: %s\n", message.c_str());
  }
  auto kind = spec->settings.find("budget_kind");
  const bool modeled =
      kind != spec->settings.end() && kind->second == "modeled";
  const std::string note = absl::StrCat(
      "Aggregated by `ponder sweep --aggregate` from runs made by separate "
      "processes (`ponder sweep --only_index`, e.g. one Kubernetes pod "
      "each). ",
      modeled ? "Under a modeled budget a run's results do not depend on "
                "the machine it ran on."
              : "Under a wall or CPU budget the runs compare fairly only if "
                "every one had the same resources.");
  const std::string hint =
      unfinished.empty()
          ? std::string()
          : absl::StrCat(
                "missing (index name): ", absl::StrJoin(unfinished, ", "),
                "; run those indexes and aggregate again.");
  if (absl::Status written =
          WriteTables(dir, *spec, spec->Runs(), {note}, hint);
      !written.ok()) {
    return Fail(written, 1);
  }
  return WriteFigures(dir);
}

int SweepMain(const std::vector<char*>& args) {
  if (!args.empty()) {
    std::fprintf(stderr, "ponder sweep: unexpected argument '%s'\n", args[0]);
    return 2;
  }
  if (const std::string dir = absl::GetFlag(FLAGS_aggregate); !dir.empty()) {
    return Aggregate(dir);
  }
  if (const std::string dir = absl::GetFlag(FLAGS_unfinished); !dir.empty()) {
    return PrintUnfinished(dir);
  }
  absl::StatusOr<ValidatedSweep> sweep = ReadSweepFlags();
  if (!sweep.ok()) return Fail(sweep.status(), 2);
  const std::string dir = absl::GetFlag(FLAGS_out);
  const std::string emit = absl::GetFlag(FLAGS_emit);
  const std::string only_index = absl::GetFlag(FLAGS_only_index);
  if (!emit.empty()) {
    if (emit != "k8s" && emit != "slurm") {
      return Fail(absl::InvalidArgumentError(absl::StrCat(
                      "--emit must be k8s (Kubernetes manifests) or slurm "
                      "(Slurm job scripts), got '",
                      emit, "'")),
                  2);
    }
    if (!only_index.empty()) {
      return Fail(absl::InvalidArgumentError(
                      "--emit runs nothing: it takes no --only_index"),
                  2);
    }
    return emit == "k8s" ? EmitManifests(dir, *sweep)
                         : EmitSlurmScripts(dir, *sweep);
  }
  if (!only_index.empty()) {
    absl::StatusOr<size_t> index =
        ResolveIndex(only_index, sweep->spec.Runs().size());
    if (!index.ok()) return Fail(index.status(), 2);
    return RunOneIndex(dir, *sweep, *index);
  }
  absl::StatusOr<int> parallel =
      ResolveParallel(absl::GetFlag(FLAGS_parallel), sweep->base);
  if (!parallel.ok()) return Fail(parallel.status(), 2);
  absl::StatusOr<std::string> fairness = FairnessNote(*parallel, sweep->base);
  if (!fairness.ok()) return Fail(fairness.status(), 2);
  // Held until this process ends: one sweep at a time in a directory.
  absl::StatusOr<SweepLock> lock = PrepareSweepDir(dir, sweep->spec);
  if (!lock.ok()) return Fail(lock.status(), 2);
  std::printf("%s\n", fairness->c_str());
  absl::StatusOr<std::unique_ptr<MetricsServer>> metrics =
      SweepMetricsIfAsked(dir);
  if (!metrics.ok()) return Fail(metrics.status(), 2);
  absl::StatusOr<std::unique_ptr<PageServer>> page =
      ServeIfAsked(dir, ServedKind::kSweep);
  if (!page.ok()) return Fail(page.status(), 2);

  InstallInterruptHandler();
  absl::StatusOr<SweepRunnerReport> report =
      RunSweep(RunnerOptions(dir, *sweep, *parallel));
  if (!report.ok()) return Fail(report.status(), 1);
  if (absl::Status written =
          WriteTables(dir, sweep->spec, sweep->spec.Runs(), {*fairness},
                      "rerun the same command to finish the rest.");
      !written.ok()) {
    return Fail(written, 1);
  }
  if (report->interrupted) return 130;
  if (int code = WriteFigures(dir); code != 0) return code;
  if (!report->failures.empty()) {
    return Fail(absl::InternalError(absl::StrCat(
                    report->failures.size(),
                    " run(s) failed; rerun the same command to redo them")),
                1);
  }
  return 0;
}

// The flags of `ponder sweep`: SweepFlagNames(), its own and the Slurm
// scripts'.
std::vector<std::string_view> SweepCommandFlags() {
  std::vector<std::string_view> names = SweepFlagNames(
      {"seeds", "grid", "rule_n_mcts", "only_index", "emit", "aggregate",
       "allow_missing", "unfinished", "metrics_bind", "serve", "serve_bind"});
  names.insert(names.end(), std::begin(kSlurmFlags), std::end(kSlurmFlags));
  return names;
}

}  // namespace

extern const Subcommand kSweepCommand = {
    .name = "sweep",
    .summary =
        "run a (grid x planning x n_mcts x seeds) sweep of experiments and "
        "aggregate it; or one run of it, its Kubernetes or Slurm jobs, or "
        "only its tables",
    .flags = SweepCommandFlags(),
    .run = SweepMain,
};

}  // namespace ponder::cli
