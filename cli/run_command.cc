// `ponder run`: one run, a learner and --actors actors on loopback with
// CURVE keys of its own (cli/run_keys.h), with live progress and the
// summary at the end (experiment/run_launcher.h); --resume continues one
// that stopped unfinished; --emit=slurm runs nothing but writes the Slurm
// job that runs it on a cluster (experiment/slurm_scripts.h). Exits 0 only
// if the run finished (or the job was written), 130 if interrupted, 2 for
// bad flags, 1 otherwise.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "cli/emit_flag.h"
#include "cli/experiment_flags.h"
#include "cli/flag_values.h"
#include "cli/out_flag.h"
#include "cli/resume_flag.h"
#include "cli/run_keys.h"
#include "cli/slurm_flags.h"
#include "cli/subcommand.h"
#include "cli/watch_flags.h"
#include "common/interrupt.h"
#include "common/status_macros.h"
#include "experiment/progress_view.h"
#include "experiment/run_launcher.h"
#include "experiment/slurm_scripts.h"
#include "rundir/run_directory.h"
#include "rundir/run_reader.h"
#include "rundir/run_writer.h"

ABSL_FLAG(int, restart_actors, 0,
          "How often each actor's place may get a new actor, with the same "
          "name and flags, after one failed. A failed actor never stops the "
          "run; only when every one has failed with no restart left is the "
          "learner stopped.");

namespace ponder::cli {
namespace {

std::vector<std::string_view> RunFlagNames() {
  std::vector<std::string_view> names =
      ExperimentFlagNames({"out", "resume", "restart_actors", "emit",
                           "metrics_bind", "serve", "serve_bind"});
  for (std::string_view name : kSlurmFlags) names.push_back(name);
  return names;
}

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

// The configuration the run in `dir` had, for --resume: refused if the run
// finished, still runs, or a flag on the command line disagrees with it.
absl::StatusOr<ExperimentConfig> ResumedConfig(const std::string& dir) {
  if (dir.empty()) {
    return absl::InvalidArgumentError(
        "--resume needs --out naming the run directory to continue");
  }
  absl::StatusOr<ExperimentConfig> ran = ReadRunConfig(dir);
  if (!ran.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("--resume: --out=", dir,
                     " holds no run to continue: ", ran.status().message()));
  }
  const RunLiveness liveness = RunLivenessNow(dir);
  if (liveness.liveness == Liveness::kFinished &&
      !FinishedWithoutCheckpoint(dir)) {
    return absl::FailedPreconditionError(absl::StrCat(
        "--resume: the run in ", dir,
        " has finished; there is nothing to continue (summary.json)"));
  }
  if (liveness.liveness == Liveness::kLive) {
    return absl::FailedPreconditionError(
        absl::StrCat("--resume: the run in ", dir, " is still running (",
                     liveness.reason, "); stop it first"));
  }
  // A flag may repeat the run's setting; one that changes it would make the
  // run's two parts two experiments.
  const SettingTexts given = ExperimentFlagTexts();
  std::vector<std::string> conflicts;
  const SettingTexts ran_texts = ToSettingTexts(*ran);
  for (std::string_view flag : ExperimentFlagNames()) {
    const std::string name(flag);
    if (!FlagGivenOnCommandLine(name)) continue;
    SettingTexts texts = ran_texts;
    texts[name] = given.at(name);
    absl::StatusOr<ExperimentConfig> changed = CheckedExperimentConfig(texts);
    if (!changed.ok() || !(*changed == *ran)) {
      conflicts.push_back(absl::StrCat("--", name, "=", given.at(name),
                                       " (the run has ", ran_texts.at(name),
                                       ")"));
    }
  }
  if (!conflicts.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--resume continues the run in ", dir,
        " with the configuration it has; these flags disagree with it: ",
        absl::StrJoin(conflicts, ", "), ". Drop them"));
  }
  return ran;
}

// --emit=slurm: the job script of the run in `out`, which must hold no run.
int EmitSlurmJob(const std::string& out) {
  absl::StatusOr<ExperimentConfig> config = ExperimentConfigFromFlags();
  absl::Status valid = config.status();
  if (valid.ok() && out.empty()) {
    valid = absl::InvalidArgumentError(
        "--out must name the run directory the job creates, e.g. "
        "--out=runs/exp1 on storage every node sees");
  }
  // Refused now, not by the learner when the job starts.
  std::error_code error;
  if (valid.ok() && std::filesystem::exists(out, error)) {
    valid = RunWriter::CheckNewRunDirectory(out);
  }
  if (valid.ok() && (absl::GetFlag(FLAGS_resume) ||
                     absl::GetFlag(FLAGS_restart_actors) != 0)) {
    valid = absl::InvalidArgumentError(
        "--emit=slurm writes a new run's job: it takes no --resume or "
        "--restart_actors");
  }
  absl::StatusOr<SlurmJobOptions> job =
      valid.ok() ? SlurmJobFromFlags(/*default_cpus=*/1) : valid;
  if (!job.ok()) {
    std::fprintf(stderr, "ponder run: %s\n",
                 std::string(job.status().message()).c_str());
    return 2;
  }
  RunSlurmOptions options;
  options.config = *config;
  options.run_dir = std::filesystem::absolute(out).lexically_normal().string();
  options.job = *std::move(job);
  if (absl::Status written = WriteRunSlurmScript(options); !written.ok()) {
    std::fprintf(stderr, "ponder run: %s\n",
                 std::string(written.message()).c_str());
    return absl::IsInvalidArgument(written) ? 2 : 1;
  }
  const RunDirectory run(options.run_dir);
  std::printf(
      "%s: the Slurm job of the run, a learner and %d actor(s) as its %d "
      "tasks\n"
      "submit:    sbatch %s\n"
      "results:   %s (the job's exit status is the learner's)\n",
      out.c_str(), options.config.actors, options.config.actors + 1,
      run.slurm_job().c_str(), run.summary().c_str());
  return 0;
}

int RunMain(const std::vector<char*>& args) {
  if (!args.empty()) {
    std::fprintf(stderr, "ponder run: unexpected argument '%s'\n", args[0]);
    return 2;
  }
  if (const std::string emit = absl::GetFlag(FLAGS_emit); !emit.empty()) {
    if (emit != "slurm") {
      std::fprintf(stderr,
                   "ponder run: --emit must be slurm (a Slurm job), got "
                   "'%s'\n",
                   emit.c_str());
      return 2;
    }
    return EmitSlurmJob(absl::GetFlag(FLAGS_out));
  }
  const std::string out = absl::GetFlag(FLAGS_out);
  const bool resume = absl::GetFlag(FLAGS_resume);
  absl::StatusOr<ExperimentConfig> config =
      resume ? ResumedConfig(out) : ExperimentConfigFromFlags();
  absl::Status valid = config.status();
  if (valid.ok() && !resume) valid = CheckFreshRunDir(out);
  const int restart_actors = absl::GetFlag(FLAGS_restart_actors);
  if (const std::string metrics = absl::GetFlag(FLAGS_metrics_bind);
      valid.ok() && !metrics.empty()) {
    valid = ParseHttpBind(metrics, "--metrics_bind").status();
  }
  if (valid.ok() && restart_actors < 0) {
    valid = absl::InvalidArgumentError(absl::StrCat(
        "--restart_actors must be at least 0, got ", restart_actors));
  }
  if (!valid.ok()) {
    std::fprintf(stderr, "ponder run: %s\n",
                 std::string(valid.message()).c_str());
    return 2;
  }
  // Up before the run, so the page shows it from its first line.
  absl::StatusOr<std::unique_ptr<PageServer>> page =
      ServeIfAsked(out, ServedKind::kRun);
  if (!page.ok()) {
    std::fprintf(stderr, "ponder run: --serve: %s\n",
                 std::string(page.status().message()).c_str());
    return 2;
  }
  // Made for this run only, so that no other local user can join it.
  absl::StatusOr<RunKeys> keys = RunKeys::Make();
  if (!keys.ok()) {
    std::fprintf(stderr, "ponder run: %s\n",
                 std::string(keys.status().message()).c_str());
    return 1;
  }
  InstallInterruptHandler();
  RunLaunchOptions options;
  options.learner_flags = keys->LearnerFlags();
  options.actor_flags = keys->ActorFlags();
  options.out_dir = out;
  options.config = *config;
  options.rewrite_line = isatty(STDOUT_FILENO) != 0;
  options.restart_actors = restart_actors;
  options.resume = resume;
  if (const std::string metrics = absl::GetFlag(FLAGS_metrics_bind);
      !metrics.empty()) {
    options.learner_flags.push_back("--metrics_bind=" + metrics);
  }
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
  if (outcome->interrupted) return 130;
  if (summary->finished && FinishedWithoutCheckpoint(out)) {
    std::printf(
        "note: the run finished, but its final checkpoint could not be "
        "written (see %s/logs/learner.log); `ponder run --resume --out=%s` "
        "runs its last part again to write one\n",
        out.c_str(), out.c_str());
  }
  if (!summary->finished) {
    std::fflush(stdout);
    std::fprintf(stderr,
                 "ponder run: the run did not finish: the learner was stopped "
                 "before the budget was spent (see %s/logs/learner.log); "
                 "`ponder run --resume --out=%s` continues it\n",
                 out.c_str(), out.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

extern const Subcommand kRunCommand = {
    .name = "run",
    .summary =
        "run one experiment: a learner and actors on this machine, or its "
        "Slurm job",
    .flags = RunFlagNames(),
    .run = RunMain,
};

}  // namespace ponder::cli
