#include "experiment/sweep_runner.h"

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <filesystem>
#include <numeric>
#include <set>
#include <system_error>
#include <thread>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "common/clock.h"
#include "common/file_util.h"
#include "common/interrupt.h"
#include "common/status_macros.h"
#include "experiment/child_process.h"
#include "experiment/progress_view.h"
#include "experiment/status_line.h"
#include "rundir/run_reader.h"
#include "settings/experiment_settings.h"
#include "sweepdir/sweep_directory.h"

namespace ponder {
namespace {

constexpr int kLogTailLines = 12;

std::string Duration(double seconds) {
  seconds = std::max(0.0, seconds);
  const int total = static_cast<int>(std::lround(seconds));
  if (total >= 3600) {
    return absl::StrFormat("%dh%02dm", total / 3600, total / 60 % 60);
  }
  if (total >= 60) return absl::StrFormat("%dm%02ds", total / 60, total % 60);
  return absl::StrFormat("%ds", total);
}

struct ActiveRun {
  SweepRun run;
  std::string dir;
  ChildProcess child;
  double started = 0.0;
};

}  // namespace

absl::StatusOr<SweepRunnerReport> RunSweep(const SweepRunnerOptions& options) {
  if (options.parallel < 1) {
    return absl::InvalidArgumentError("--parallel must be at least 1");
  }
  const SweepDirectory sweep(options.out_dir);
  std::error_code error;
  std::filesystem::create_directories(sweep.runs(), error);
  if (!error) std::filesystem::create_directories(sweep.logs(), error);
  if (error) {
    return absl::InternalError(absl::StrCat(
        "cannot create folders in ", options.out_dir, ": ", error.message()));
  }

  SweepRunnerReport report;
  std::deque<SweepRun> pending;
  for (const SweepRun& run : options.runs) {
    const std::string dir = sweep.Run(run.Name());
    if (RunFinished(dir)) {
      ++report.skipped;
    } else {
      pending.push_back(run);
    }
  }
  const int total = report.skipped + static_cast<int>(pending.size());
  StatusLine display(options.display, options.rewrite_line,
                     options.plain_line_every_s);
  display.Say(absl::StrCat("sweep ", options.out_dir, ": ", total, " runs, ",
                           report.skipped, " already finished, ",
                           pending.size(), " to run, ", options.parallel,
                           " at a time"));

  std::vector<ActiveRun> active;
  std::vector<double> durations;
  auto start = [&](const SweepRun& run,
                   const std::string& dir) -> absl::Status {
    std::error_code remove_error;
    std::filesystem::remove_all(dir, remove_error);  // an unfinished attempt
    if (remove_error) {
      return absl::InternalError(
          absl::StrCat("cannot clear ", dir, ": ", remove_error.message()));
    }
    PONDER_ASSIGN_OR_RETURN(ExperimentConfig config,
                            run.ConfigFrom(options.base));
    std::vector<std::string> argv = {options.binary, "run", "--out=" + dir};
    for (std::string& arg : ToFlagArgs(config)) {
      argv.push_back(std::move(arg));
    }
    const std::string log = sweep.RunLog(run.Name());
    std::filesystem::remove(log, remove_error);
    PONDER_ASSIGN_OR_RETURN(
        ChildProcess child,
        ChildProcess::Spawn(
            {.argv = argv, .log_path = log, .name = run.Name()}));
    active.push_back({run, dir, std::move(child), MonotonicSeconds()});
    return absl::OkStatus();
  };
  // A run whose learner is still live (one of a sweep that was killed,
  // writing its report) keeps its place in the queue until it ends: two
  // learners never write one directory.
  std::set<std::string> said_live;
  auto start_ready = [&]() -> absl::Status {
    for (size_t left = pending.size();
         left > 0 && static_cast<int>(active.size()) < options.parallel;
         --left) {
      SweepRun run = pending.front();
      pending.pop_front();
      const std::string dir = sweep.Run(run.Name());
      const RunLiveness liveness = RunLivenessNow(dir);
      if (liveness.liveness == Liveness::kFinished) {
        ++report.skipped;
      } else if (liveness.liveness == Liveness::kLive) {
        if (said_live.insert(run.Name()).second) {
          display.Say(absl::StrCat(run.Name(), ": its run is still live (",
                                   liveness.reason,
                                   "); it is redone once that ends"));
        }
        pending.push_back(run);
      } else {
        PONDER_RETURN_IF_ERROR(start(run, dir));
      }
    }
    return absl::OkStatus();
  };

  while (!pending.empty() || !active.empty()) {
    if (InterruptRequested()) {
      display.Say(
          "interrupted: stopping the running runs (they keep what "
          "they recorded and are redone next time)");
      for (ActiveRun& a : active) a.child.Signal(SIGINT);
      for (ActiveRun& a : active) a.child.Stop(30.0);
      report.interrupted = true;
      return report;
    }
    PONDER_RETURN_IF_ERROR(start_ready());
    for (auto it = active.begin(); it != active.end();) {
      std::optional<int> code = it->child.Poll();
      if (!code.has_value()) {
        ++it;
        continue;
      }
      if (*code == 0 && RunFinished(it->dir)) {
        ++report.finished;
        durations.push_back(MonotonicSeconds() - it->started);
      } else {
        const std::string failure = absl::StrCat(
            it->run.Name(), ": exited with code ", *code,
            " without a finished summary; last lines of ", it->child.log_path(),
            ":\n", TailOfFile(it->child.log_path(), kLogTailLines));
        display.Say(failure);
        report.failures.push_back(failure);
      }
      it = active.erase(it);
    }
    const double expected =
        durations.empty()
            ? options.expected_run_s
            : std::accumulate(durations.begin(), durations.end(), 0.0) /
                  durations.size();
    double work_left = expected * pending.size();
    std::vector<std::string> running;
    for (const ActiveRun& a : active) {
      work_left += std::max(0.0, expected - (MonotonicSeconds() - a.started));
      running.push_back(absl::StrCat(
          a.run.Name(), " (", FormatRunStanding(RunLivenessNow(a.dir)), ")"));
    }
    const int done = report.skipped + report.finished +
                     static_cast<int>(report.failures.size());
    display.Show(absl::StrCat("sweep: ", done, "/", total, " runs done",
                              running.empty() ? "" : " | running ",
                              absl::StrJoin(running, ", "), " | about ",
                              Duration(work_left / options.parallel), " left"),
                 /*force=*/false);
    if (!pending.empty() || !active.empty()) {
      std::this_thread::sleep_for(
          std::chrono::duration<double>(options.poll_every_s));
    }
  }
  display.Say(absl::StrCat("sweep: ", report.skipped + report.finished, "/",
                           total, " runs finished (", report.skipped,
                           " before this invocation), ", report.failures.size(),
                           " failed"));
  return report;
}

}  // namespace ponder
