// Child processes for `ponder run` and `ponder sweep`: spawn a program with
// its stdout and stderr appended to a log file, poll it, signal it, reap it,
// and hear its last word when the log cannot hold it.
//
//   PONDER_ASSIGN_OR_RETURN(
//       ChildProcess learner,
//       ChildProcess::Spawn({.argv = {"/proc/self/exe", "learner", ...},
//                            .log_path = dir + "/logs/learner.log"}));
//   while (!learner.Poll().has_value()) { ... }
//   int code = *learner.Poll();  // exit code, or 128 + signal
//
// Each child gets its own process group, so a Ctrl-C at the terminal reaches
// only the parent, which then decides in which order its children stop.
// A ChildProcess that is destroyed while its child still runs kills it
// (SIGKILL) and reaps it, so no child outlives an early error return; and a
// child gets SIGTERM from the kernel when its parent dies, even by SIGKILL
// (PR_SET_PDEATHSIG), so none outlives a killed `ponder run` or `ponder
// sweep` either. That signal follows the thread that called Spawn: spawn
// from a thread that lives as long as the child should (the main thread).
#ifndef PONDER_EXPERIMENT_CHILD_PROCESS_H_
#define PONDER_EXPERIMENT_CHILD_PROCESS_H_

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace ponder {

struct SpawnOptions {
  std::vector<std::string> argv;  // required; argv[0] is the program path
  std::string log_path;           // required; created or appended to
  std::string name;               // for messages; default: argv[0]
  // Give the child a pipe for its last word (common/exit_reason.h), which
  // exit_reason() returns once it has ended: it reaches the parent even when
  // the log cannot be written.
  bool exit_reason = false;
};

class ChildProcess {
 public:
  // Fails, naming the program, if the log cannot be opened or the program
  // cannot be started.
  static absl::StatusOr<ChildProcess> Spawn(const SpawnOptions& options);

  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess();

  const std::string& name() const { return name_; }
  const std::string& log_path() const { return log_path_; }
  pid_t pid() const { return pid_; }
  // What the child reported with ReportExitReason, once Poll() has seen it
  // end; empty if nothing (or not asked for).
  const std::string& exit_reason() const { return exit_reason_; }

  // The exit code once the child has ended (128 + N if signal N killed it),
  // without blocking; nullopt while it runs.
  std::optional<int> Poll();
  // Waits up to `timeout_s` seconds for the child to end; returns its exit
  // code, or nullopt if it still runs.
  std::optional<int> WaitFor(double timeout_s);
  // Sends `signal` if the child still runs.
  void Signal(int signal);
  // SIGTERM, then SIGKILL if it has not ended after `grace_s`; returns the
  // exit code.
  int Stop(double grace_s);

 private:
  ChildProcess(pid_t pid, std::string name, std::string log_path,
               int exit_reason_fd)
      : pid_(pid),
        name_(std::move(name)),
        log_path_(std::move(log_path)),
        exit_reason_fd_(exit_reason_fd) {}
  // Takes what the exit-reason pipe holds, then closes it.
  void TakeExitReason();

  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  std::string name_;
  std::string log_path_;
  int exit_reason_fd_ = -1;  // the pipe's read end, if asked for
  std::string exit_reason_;
};

// The last `max_lines` lines of a file (for a failed child's error), or a
// note saying it could not be read.
std::string TailOfFile(const std::string& path, int max_lines);

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_CHILD_PROCESS_H_
