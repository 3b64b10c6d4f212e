#include "experiment/slurm_scripts.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/string_view.h"
#include "common/file_util.h"
#include "common/status_macros.h"
#include "experiment/sweep_manifests.h"
#include "rundir/run_directory.h"
#include "settings/experiment_settings.h"
#include "sweepdir/sweep_directory.h"

namespace ponder {
namespace {

namespace fs = std::filesystem;

// `word` as one word of a POSIX shell: as it is if it holds nothing the
// shell would read, else in single quotes.
std::string ShellWord(absl::string_view word) {
  const bool plain =
      !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
        return absl::ascii_isalnum(c) ||
               absl::string_view("_-+=/.,:@%").find(c) !=
                   absl::string_view::npos;
      });
  if (plain) return std::string(word);
  std::string quoted = "'";
  for (const char c : word) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

std::string ShellWords(const std::vector<std::string>& words) {
  std::vector<std::string> quoted;
  for (const std::string& word : words) quoted.push_back(ShellWord(word));
  return absl::StrJoin(quoted, " ");
}

// An option that must be one word: no whitespace, quotes or line breaks.
absl::Status CheckWord(absl::string_view flag, absl::string_view value) {
  for (const char c : value) {
    if (absl::ascii_isspace(c) || c == '"' || c == '\'' || c == '\\') {
      return absl::InvalidArgumentError(absl::StrCat(
          "--", flag, " must be one word for an #SBATCH line, got '", value,
          "'"));
    }
  }
  return absl::OkStatus();
}

// The #SBATCH lines every job of `job` has, after `first` (the job's own).
std::string SbatchLines(const std::vector<std::string>& first,
                        const SlurmJobOptions& job) {
  std::vector<std::string> options = first;
  options.push_back(absl::StrCat("--cpus-per-task=", job.cpus_per_task));
  options.push_back("--mem-per-cpu=" + job.mem_per_cpu);
  if (!job.partition.empty()) options.push_back("--partition=" + job.partition);
  if (!job.time_limit.empty()) options.push_back("--time=" + job.time_limit);
  options.insert(options.end(), job.sbatch.begin(), job.sbatch.end());
  std::string lines;
  for (const std::string& option : options) {
    absl::StrAppend(&lines, "#SBATCH ", option, "\n");
  }
  return lines;
}

absl::Status MakeFolder(const std::string& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) {
    return absl::InternalError(
        absl::StrCat("cannot create ", dir, ": ", error.message()));
  }
  return absl::OkStatus();
}

std::string ArrayScript(const SweepSlurmOptions& options) {
  const SweepDirectory sweep(options.sweep_dir);
  const size_t runs = options.spec.Runs().size();
  std::string array = absl::StrCat("--array=0-", runs - 1);
  if (options.throttle > 0) absl::StrAppend(&array, "%", options.throttle);
  return absl::StrCat(
      "#!/bin/bash\n"
      "# Written by `ponder sweep --emit=slurm`: one array task per run of "
      "the\n"
      "# sweep of ../",
      kSweepConfigFile,
      "; task I does run I of the grid order (`ponder\n"
      "# sweep --help`, --only_index). ",
      kSlurmSubmitFile,
      " submits the runs not yet\n"
      "# finished; `sbatch ",
      kSlurmArrayFile, "` alone submits every index.\n",
      SbatchLines({"--job-name=ponder-sweep", array,
                   "--output=" + sweep.slurm_logs() + "/array-%A_%a.out"},
                  options.job),
      "ponder=", ShellWord(options.job.ponder), "\n", "exec \"$ponder\" ",
      ShellWords(IndexRunArgs(options.spec, options.sweep_dir)), "\n");
}

std::string AggregateScript(const SweepSlurmOptions& options) {
  const SweepDirectory sweep(options.sweep_dir);
  SlurmJobOptions job = options.job;
  job.cpus_per_task = 1;
  std::vector<std::string> args = {"sweep", "--aggregate=" + sweep.dir(),
                                   "--allow_missing"};
  if (!options.plot) args.push_back("--noplot");
  return absl::StrCat(
      "#!/bin/bash\n"
      "# Written by `ponder sweep --emit=slurm`: ",
      kResultsFile, ", ", kSweepCsvFile,
      " and the\n"
      "# figures of the finished runs, the missing ones named. ",
      kSlurmSubmitFile,
      "\n"
      "# submits it to start once the array has ended, however its tasks "
      "did.\n",
      SbatchLines({"--job-name=ponder-sweep-aggregate",
                   "--output=" + sweep.slurm_logs() + "/aggregate-%j.out"},
                  job),
      "ponder=", ShellWord(options.job.ponder), "\n", "exec \"$ponder\" ",
      ShellWords(args), "\n");
}

std::string SubmitScript(const SweepSlurmOptions& options) {
  const SweepDirectory sweep(options.sweep_dir);
  const std::string throttle =
      options.throttle > 0 ? absl::StrCat("%", options.throttle) : "";
  return absl::StrCat(
      "#!/bin/sh\n"
      "# Written by `ponder sweep --emit=slurm`: submits the runs of the "
      "sweep\n"
      "# not yet finished as a job array (",
      kSlurmArrayFile,
      ") and, once the array has\n"
      "# ended however its tasks did (afterany), the aggregation\n"
      "# (",
      kSlurmAggregateFile,
      "); prints both job ids. After a cancelled or failed\n"
      "# array, once none of its tasks is left in squeue, run it again: it\n"
      "# submits only what has not finished.\n"
      "set -eu\n"
      "ponder=",
      ShellWord(options.job.ponder), "\nsweep=", ShellWord(sweep.dir()),
      "\n"
      "indexes=$(\"$ponder\" sweep --unfinished=\"$sweep\")\n"
      "dependency=\n"
      "if [ -n \"$indexes\" ]; then\n"
      "  array=$(sbatch --parsable --array=\"$indexes",
      throttle, "\" ", ShellWord(sweep.slurm_array()),
      ")\n"
      "  array=${array%%;*}\n"
      "  echo \"array job: $array (indexes $indexes)\"\n"
      "  dependency=--dependency=afterany:$array\n"
      "else\n"
      "  echo \"every run has finished: nothing to run\"\n"
      "fi\n"
      "aggregate=$(sbatch --parsable $dependency ",
      ShellWord(sweep.slurm_aggregate()),
      ")\n"
      "echo \"aggregation job: ${aggregate%%;*}\"\n");
}

std::string RunScript(const RunSlurmOptions& options) {
  const RunDirectory run(options.run_dir);
  std::vector<std::string> settings;
  for (const std::string& arg : ToFlagArgs(options.config)) {
    settings.push_back(ShellWord(arg));
  }
  return absl::StrCat(
      "#!/bin/bash\n"
      "# Written by `ponder run --emit=slurm`: one run, its learner and "
      "its\n"
      "# ",
      options.config.actors,
      " actor(s) as the tasks of one job, on any nodes of the allocation\n"
      "# (experiment/slurm_scripts.h). Submit it with\n"
      "#   sbatch ",
      run.slurm_job(), "\n",
      SbatchLines({"--job-name=ponder-run",
                   absl::StrCat("--ntasks=", options.config.actors + 1),
                   "--output=" + run.slurm_job_output(), "--no-requeue"},
                  options.job),
      "set -uo pipefail\n"
      "ponder=",
      ShellWord(options.job.ponder), "\nrun=", ShellWord(run.dir()),
      "\nsettings=(", absl::StrJoin(settings, " "),
      ")\n"
      "keys=",
      ShellWord(run.slurm_keys()),
      "\nhost_file=", ShellWord(run.slurm_learner_host()),
      "\nexit_file=", ShellWord(run.slurm_learner_exit()),
      "\nendpoint_file=", ShellWord(run.endpoint()),
      "\n"
      "\n"
      "if [[ ${1:-} != task ]]; then\n"
      "  # The batch step: this job's keys, nothing left from an earlier "
      "job, then\n"
      "  # every task; the job ends as the learner did.\n"
      "  if [[ -e ",
      ShellWord(run.config()),
      " ]]; then\n"
      "    echo \"$run already holds a run: a run never overwrites another\" "
      ">&2\n"
      "    exit 2\n"
      "  fi\n"
      "  rm -rf \"$keys\" \"$host_file\" \"$exit_file\" \"$endpoint_file\"\n"
      "  mkdir -p \"$run/logs\"\n"
      "  \"$ponder\" keygen --out=\"$keys\" --name=learner >/dev/null &&\n"
      "    \"$ponder\" keygen --out=\"$keys/clients\" --name=actor >/dev/null "
      "||\n"
      "    exit 1\n"
      "  srun --kill-on-bad-exit=1 bash ",
      ShellWord(run.slurm_job()),
      " task\n"
      "  code=$?\n"
      "  [[ -s $exit_file ]] && exit \"$(cat \"$exit_file\")\"\n"
      "  exit \"$code\"\n"
      "fi\n"
      "\n"
      "if [[ $SLURM_PROCID == 0 ]]; then\n"
      "  # The learner, on every interface of its node; actors on other "
      "nodes\n"
      "  # reach it by this host's name.\n"
      "  hostname >\"$host_file.tmp\" && mv \"$host_file.tmp\" "
      "\"$host_file\"\n"
      "  \"$ponder\" learner --bind='tcp://*:*' --out=\"$run\" \\\n"
      "    --curve_key=\"$keys/learner.key\" "
      "--authorized_keys=\"$keys/clients\" \\\n"
      "    \"${settings[@]}\" >>\"$run/logs/learner.log\" 2>&1\n"
      "  code=$?\n"
      "  echo \"$code\" >\"$exit_file\"\n"
      "  exit \"$code\"\n"
      "fi\n"
      "\n"
      "# An actor: waits until the learner says where it listens. One that "
      "fails\n"
      "# leaves the run to the others, as in `ponder run`.\n"
      "name=actor-$((SLURM_PROCID - 1))\n"
      "for _ in $(seq 1200); do\n"
      "  [[ -s $endpoint_file && -s $host_file ]] && break\n"
      "  sleep 0.25\n"
      "done\n"
      "endpoint=$(cat \"$endpoint_file\") || exit 0\n"
      "\"$ponder\" actor --connect=\"tcp://$(cat \"$host_file\"):"
      "${endpoint##*:}\" \\\n"
      "  --actor_name=\"$name\" --curve_key=\"$keys/clients/actor.key\" \\\n"
      "  --learner_key=\"$keys/learner.pub\" \"${settings[@]}\" \\\n"
      "  >>\"$run/logs/$name.log\" 2>&1 ||\n"
      "  echo \"$name exited with $? (see $run/logs/$name.log)\" >&2\n"
      "exit 0\n");
}

}  // namespace

absl::Status CheckSlurmJobOptions(const SlurmJobOptions& job) {
  if (job.ponder.empty() || job.ponder.front() != '/') {
    return absl::InvalidArgumentError(
        absl::StrCat("the Slurm scripts need ponder's absolute path, got '",
                     job.ponder, "'"));
  }
  if (job.cpus_per_task < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--slurm_cpus_per_task must be at least 1, got ", job.cpus_per_task));
  }
  PONDER_RETURN_IF_ERROR(CheckWord("slurm_partition", job.partition));
  PONDER_RETURN_IF_ERROR(CheckWord("slurm_time", job.time_limit));
  PONDER_RETURN_IF_ERROR(CheckWord("slurm_mem_per_cpu", job.mem_per_cpu));
  if (job.mem_per_cpu.empty()) {
    return absl::InvalidArgumentError(
        "--slurm_mem_per_cpu must be a size, e.g. 1G");
  }
  for (const std::string& line : job.sbatch) {
    if (line.empty() || line.front() != '-' ||
        line.find_first_of("\r\n") != std::string::npos) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--slurm_sbatch must be one sbatch option per flag, e.g. "
          "--slurm_sbatch=--account=lab, got '",
          line, "'"));
    }
  }
  return absl::OkStatus();
}

absl::Status WriteSweepSlurmScripts(const SweepSlurmOptions& options) {
  PONDER_RETURN_IF_ERROR(CheckSlurmJobOptions(options.job));
  PONDER_RETURN_IF_ERROR(CheckWord("out", options.sweep_dir));
  const SweepDirectory sweep(options.sweep_dir);
  PONDER_RETURN_IF_ERROR(MakeFolder(sweep.slurm_logs()));
  PONDER_RETURN_IF_ERROR(
      WriteFileAtomically(sweep.slurm_array(), ArrayScript(options)));
  PONDER_RETURN_IF_ERROR(
      WriteFileAtomically(sweep.slurm_aggregate(), AggregateScript(options)));
  PONDER_RETURN_IF_ERROR(
      WriteFileAtomically(sweep.slurm_submit(), SubmitScript(options)));
  std::error_code error;
  fs::permissions(
      sweep.slurm_submit(),
      fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
      fs::perm_options::add, error);
  if (error) {
    return absl::InternalError(absl::StrCat("cannot make ",
                                            sweep.slurm_submit(),
                                            " executable: ", error.message()));
  }
  return absl::OkStatus();
}

absl::Status WriteRunSlurmScript(const RunSlurmOptions& options) {
  PONDER_RETURN_IF_ERROR(CheckSlurmJobOptions(options.job));
  PONDER_RETURN_IF_ERROR(CheckWord("out", options.run_dir));
  const RunDirectory run(options.run_dir);
  PONDER_RETURN_IF_ERROR(MakeFolder(run.slurm()));
  return WriteFileAtomically(run.slurm_job(), RunScript(options));
}

std::string SlurmArrayIndexes(const std::vector<size_t>& indexes) {
  std::vector<std::string> ranges;
  for (size_t i = 0; i < indexes.size();) {
    size_t end = i;
    while (end + 1 < indexes.size() && indexes[end + 1] == indexes[end] + 1) {
      ++end;
    }
    ranges.push_back(end == i ? absl::StrCat(indexes[i])
                              : absl::StrCat(indexes[i], "-", indexes[end]));
    i = end + 1;
  }
  return absl::StrJoin(ranges, ",");
}

}  // namespace ponder
