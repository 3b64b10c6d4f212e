#include "experiment/run_launcher.h"

#include <signal.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <optional>
#include <system_error>
#include <thread>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/clock.h"
#include "common/file_util.h"
#include "common/interrupt.h"
#include "common/status_macros.h"
#include "experiment/child_process.h"
#include "experiment/progress_view.h"
#include "experiment/status_line.h"
#include "rundir/run_directory.h"
#include "rundir/run_reader.h"
#include "settings/experiment_settings.h"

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

// "code 3", or "code 137 (killed by signal 9: Killed)".
std::string ExitDescription(int code) {
  if (code <= 128) return absl::StrCat("code ", code);
  return absl::StrCat("code ", code, " (killed by signal ", code - 128, ": ",
                      strsignal(code - 128), ")");
}

std::string ExitWithLog(const ChildProcess& child, int code) {
  // Its last word arrives even when its log could not be written.
  const std::string said = child.exit_reason().empty()
                               ? ""
                               : absl::StrCat(": ", child.exit_reason());
  return absl::StrCat(child.name(), " exited with ", ExitDescription(code),
                      said, "; last lines of ", child.log_path(), ":\n",
                      TailOfFile(child.log_path(), kLogTailLines));
}

absl::Status ChildFailed(const ChildProcess& child, int code) {
  return absl::InternalError(ExitWithLog(child, code));
}

// One of config.actors places for an actor: the process that holds it now,
// and how often one was started again in it.
struct ActorSlot {
  std::string name;  // actor-i, the same for every process in the slot
  std::vector<std::string> argv;
  std::optional<ChildProcess> process;
  int restarts = 0;
  bool given_up = false;  // failed with no restart left
};

absl::Status StartActor(ActorSlot& slot, const RunDirectory& run) {
  PONDER_ASSIGN_OR_RETURN(ChildProcess process,
                          ChildProcess::Spawn({.argv = slot.argv,
                                               .log_path = run.log(slot.name),
                                               .name = slot.name}));
  slot.process = std::move(process);
  return absl::OkStatus();
}

void StopActors(std::vector<ActorSlot>& slots, double grace_s) {
  for (ActorSlot& slot : slots) {
    if (slot.process.has_value()) slot.process->Signal(SIGTERM);
  }
  for (ActorSlot& slot : slots) {
    if (slot.process.has_value()) slot.process->Stop(grace_s);
  }
}

// An actor that failed is reported with its log, and started again in its
// slot while restarts are left; the others go on either way. True while some
// actor still runs or will be restarted.
bool TendActors(std::vector<ActorSlot>& slots, const RunLaunchOptions& options,
                const RunDirectory& run, ProgressDisplay& display) {
  bool any_left = false;
  for (ActorSlot& slot : slots) {
    if (slot.given_up) continue;
    std::optional<int> code = slot.process->Poll();
    // One that ended cleanly was told to by the learner, which is ending.
    if (!code.has_value() || *code == 0) {
      any_left = true;
      continue;
    }
    display.Say(ExitWithLog(*slot.process, *code));
    if (slot.restarts < options.restart_actors) {
      ++slot.restarts;
      display.Say(absl::StrCat("restarting ", slot.name, " (restart ",
                               slot.restarts, " of ", options.restart_actors,
                               ")"));
      const absl::Status started = StartActor(slot, run);
      if (started.ok()) {
        any_left = true;
        continue;
      }
      display.Say(std::string(started.message()));
    }
    slot.given_up = true;
    display.Say(absl::StrCat(slot.name, " is not restarted (--restart_actors=",
                             options.restart_actors,
                             "); the run goes on without it"));
  }
  return any_left;
}

// The endpoint the learner bound, once it has written it to out_dir/endpoint;
// nullopt if SIGINT or SIGTERM came first. An error quoting the learner's log
// if it exits or publishes nothing within options.endpoint_timeout_s.
absl::StatusOr<std::optional<std::string>> AwaitEndpoint(
    ChildProcess& learner, const RunLaunchOptions& options) {
  const std::string path = RunDirectory(options.out_dir).endpoint();
  const double give_up = MonotonicSeconds() + options.endpoint_timeout_s;
  while (!InterruptRequested()) {
    // Polled before the file is read, so that a learner that published and
    // then ended before this look has published.
    const std::optional<int> code = learner.Poll();
    // The learner replaces the file atomically: present means complete.
    absl::StatusOr<std::string> endpoint = ReadEndpoint(options.out_dir);
    if (endpoint.ok() && !endpoint->empty()) return *std::move(endpoint);
    if (code.has_value()) return ChildFailed(learner, *code);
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
  if (std::filesystem::is_symlink(logs, error)) {
    return absl::FailedPreconditionError(absl::StrCat(
        logs,
        " is a symbolic link; the logs are written only inside the run "
        "directory: remove it"));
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
  if (options.resume) learner_argv.push_back("--resume");
  learner_argv.insert(learner_argv.end(), options.learner_flags.begin(),
                      options.learner_flags.end());
  learner_argv.insert(learner_argv.end(), experiment_args.begin(),
                      experiment_args.end());
  PONDER_ASSIGN_OR_RETURN(ChildProcess learner,
                          ChildProcess::Spawn({.argv = learner_argv,
                                               .log_path = run.log("learner"),
                                               .name = "learner",
                                               .exit_reason = true}));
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
  std::vector<ActorSlot> actors(actor_count);
  for (int i = 0; i < actor_count; ++i) {
    ActorSlot& slot = actors[i];
    slot.name = absl::StrCat("actor-", i);
    slot.argv = {options.binary, "actor", "--connect=" + endpoint,
                 "--actor_name=" + slot.name};
    slot.argv.insert(slot.argv.end(), options.actor_flags.begin(),
                     options.actor_flags.end());
    slot.argv.insert(slot.argv.end(), experiment_args.begin(),
                     experiment_args.end());
    if (absl::Status started = StartActor(slot, run); !started.ok()) {
      learner.Stop(options.learner_report_grace_s);
      StopActors(actors, 1.0);
      return started;
    }
  }

  ProgressDisplay display(options);
  display.Say(absl::StrCat(options.resume ? "resuming run " : "run ",
                           options.out_dir, ": learner on ", endpoint, ", ",
                           actor_count, " actor(s); logs in ", logs));
  const auto poll = std::chrono::duration<double>(options.poll_every_s);
  while (true) {
    display.Update();
    if (InterruptRequested()) {
      display.Say("interrupted: asking the learner to write its report");
      learner.Stop(options.learner_report_grace_s);
      StopActors(actors, 1.0);
      return RunOutcome{.interrupted = true};
    }
    if (std::optional<int> code = learner.Poll(); code.has_value()) {
      if (*code != 0) {
        StopActors(actors, 1.0);
        display.Close();
        return ChildFailed(learner, *code);
      }
      for (ActorSlot& slot : actors) {
        if (slot.process.has_value()) {
          slot.process->WaitFor(options.actor_exit_grace_s);
        }
      }
      for (ActorSlot& slot : actors) {
        if (slot.given_up) continue;
        const int actor_code = slot.process->Stop(1.0);
        if (actor_code != 0) {
          display.Say(absl::StrCat(
              "note: ", slot.name, " exited with ", ExitDescription(actor_code),
              " after the learner finished (", slot.process->log_path(), ")"));
        }
      }
      display.Update();
      display.Close();
      return RunOutcome{};
    }
    if (!TendActors(actors, options, run, display)) {
      display.Say(
          "every actor has failed and none is left to restart: asking the "
          "learner to write its report");
      learner.Stop(options.learner_report_grace_s);
      display.Close();
      return absl::UnavailableError(absl::StrCat(
          "every one of the ", actor_count, " actor(s) failed (see above and ",
          logs, "); the learner was stopped before the budget was spent"));
    }
    std::this_thread::sleep_for(poll);
  }
}

}  // namespace ponder
