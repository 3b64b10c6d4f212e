#include "experiment/run_launcher.h"

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <system_error>
#include <thread>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/clock.h"
#include "common/experiment_settings.h"
#include "common/file_util.h"
#include "common/interrupt.h"
#include "common/status_macros.h"
#include "experiment/child_process.h"
#include "experiment/progress_view.h"
#include "experiment/status_line.h"
#include "rundir/run_directory.h"
#include "rundir/run_reader.h"

namespace ponder {
namespace {

constexpr int kLogTailLines = 20;
constexpr int kBarWidth = 24;
// Reading the endpoint file is cheap and the actors wait on it.
constexpr double kEndpointPollS = 0.01;

// Shows progress.json as it changes: a rewritten line on a terminal,
// otherwise a plain line every few seconds and at every change of state.
class ProgressDisplay {
 public:
  explicit ProgressDisplay(const RunLaunchOptions& options)
      : run_dir_(options.out_dir),
        line_(options.display, options.rewrite_line,
              options.plain_line_every_s) {}

  void Update() {
    absl::StatusOr<RunProgress> progress = ReadRunProgress(run_dir_);
    if (!progress.ok()) return;  // not written yet
    line_.Show(FormatProgressLine(*progress, kBarWidth),
               /*force=*/progress->state != last_state_);
    last_state_ = progress->state;
  }

  void Close() { line_.Close(); }
  void Say(const std::string& message) { line_.Say(message); }

 private:
  std::string run_dir_;
  StatusLine line_;
  std::optional<proto::RunState> last_state_;
};

absl::Status ChildFailed(ChildProcess& child, int code) {
  return absl::InternalError(absl::StrCat(
      child.name(), " exited with code ", code, "; last lines of ",
      child.log_path(), ":\n", TailOfFile(child.log_path(), kLogTailLines)));
}

void StopAll(std::vector<ChildProcess>& children, double grace_s) {
  for (ChildProcess& child : children) child.Signal(SIGTERM);
  for (ChildProcess& child : children) child.Stop(grace_s);
}

// The endpoint the learner bound, once it has written it to out_dir/endpoint;
// nullopt if SIGINT or SIGTERM came first. An error quoting the learner's log
// if it exits or publishes nothing within options.endpoint_timeout_s.
absl::StatusOr<std::optional<std::string>> AwaitEndpoint(
    ChildProcess& learner, const RunLaunchOptions& options) {
  const std::string path = RunDirectory(options.out_dir).endpoint();
  const double give_up = MonotonicSeconds() + options.endpoint_timeout_s;
  while (!InterruptRequested()) {
    // The learner replaces the file atomically: present means complete.
    absl::StatusOr<std::string> endpoint = ReadEndpoint(options.out_dir);
    if (endpoint.ok() && !endpoint->empty()) return *std::move(endpoint);
    if (std::optional<int> code = learner.Poll(); code.has_value()) {
      return ChildFailed(learner, *code);
    }
    if (MonotonicSeconds() >= give_up) {
      return absl::DeadlineExceededError(absl::StrCat(
          "the learner wrote no endpoint to ", path, " within ",
          options.endpoint_timeout_s, " s; last lines of ", learner.log_path(),
          ":\n", TailOfFile(learner.log_path(), kLogTailLines)));
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(kEndpointPollS));
  }
  return std::nullopt;
}

}  // namespace

absl::StatusOr<RunOutcome> LaunchRun(const RunLaunchOptions& options) {
  if (options.out_dir.empty()) {
    return absl::InvalidArgumentError("LaunchRun: out_dir is required");
  }
  const int actor_count = options.config.actors;
  if (actor_count < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("--actors must be at least 1, got ", actor_count));
  }
  const RunDirectory run(options.out_dir);
  const std::string logs = run.logs();
  std::error_code error;
  std::filesystem::create_directories(logs, error);
  if (error) {
    return absl::InternalError(
        absl::StrCat("cannot create ", logs, ": ", error.message()));
  }
  // Only the learner this call starts may say where it listens.
  std::filesystem::remove(run.endpoint(), error);
  if (error) {
    return absl::InternalError(
        absl::StrCat("cannot remove ", run.endpoint(), ": ", error.message()));
  }

  const std::vector<std::string> experiment_args = ToFlagArgs(options.config);
  std::vector<std::string> learner_argv = {options.binary, "learner",
                                           "--bind=tcp://127.0.0.1:*",
                                           "--out=" + options.out_dir};
  learner_argv.insert(learner_argv.end(), experiment_args.begin(),
                      experiment_args.end());
  PONDER_ASSIGN_OR_RETURN(ChildProcess learner,
                          ChildProcess::Spawn({.argv = learner_argv,
                                               .log_path = run.log("learner"),
                                               .name = "learner"}));
  absl::StatusOr<std::optional<std::string>> published =
      AwaitEndpoint(learner, options);
  if (!published.ok()) {
    learner.Stop(options.learner_report_grace_s);
    return published.status();
  }
  if (!published->has_value()) {
    learner.Stop(options.learner_report_grace_s);
    return RunOutcome{.interrupted = true};
  }
  const std::string endpoint = **std::move(published);
  std::vector<ChildProcess> actors;
  for (int i = 0; i < actor_count; ++i) {
    const std::string name = absl::StrCat("actor-", i);
    std::vector<std::string> argv = {options.binary, "actor",
                                     "--connect=" + endpoint,
                                     "--actor_name=" + name};
    argv.insert(argv.end(), experiment_args.begin(), experiment_args.end());
    absl::StatusOr<ChildProcess> actor = ChildProcess::Spawn(
        {.argv = argv, .log_path = run.log(name), .name = name});
    if (!actor.ok()) {
      learner.Stop(options.learner_report_grace_s);
      StopAll(actors, 1.0);
      return actor.status();
    }
    actors.push_back(*std::move(actor));
  }

  ProgressDisplay display(options);
  display.Say(absl::StrCat("run ", options.out_dir, ": learner on ", endpoint,
                           ", ", actor_count, " actor(s); logs in ", logs));
  const auto poll = std::chrono::duration<double>(options.poll_every_s);
  while (true) {
    display.Update();
    if (InterruptRequested()) {
      display.Say("interrupted: asking the learner to write its report");
      learner.Stop(options.learner_report_grace_s);
      StopAll(actors, 1.0);
      return RunOutcome{.interrupted = true};
    }
    if (std::optional<int> code = learner.Poll(); code.has_value()) {
      if (*code != 0) {
        StopAll(actors, 1.0);
        display.Close();
        return ChildFailed(learner, *code);
      }
      for (ChildProcess& actor : actors) {
        actor.WaitFor(options.actor_exit_grace_s);
      }
      for (ChildProcess& actor : actors) {
        const int actor_code = actor.Stop(1.0);
        if (actor_code != 0) {
          display.Say(absl::StrCat("note: ", actor.name(), " exited with code ",
                                   actor_code, " after the learner finished (",
                                   actor.log_path(), ")"));
        }
      }
      display.Update();
      display.Close();
      return RunOutcome{};
    }
    for (ChildProcess& actor : actors) {
      std::optional<int> code = actor.Poll();
      if (code.has_value() && *code != 0) {
        learner.Stop(options.learner_report_grace_s);
        StopAll(actors, 1.0);
        display.Close();
        return ChildFailed(actor, *code);
      }
    }
    std::this_thread::sleep_for(poll);
  }
}

}  // namespace ponder
