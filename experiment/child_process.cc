#include "experiment/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/clock.h"
#include "common/exit_reason.h"
#include "common/file_util.h"

extern char** environ;

namespace ponder {
namespace {

int ExitCodeOf(int wait_status) {
  if (WIFEXITED(wait_status)) return WEXITSTATUS(wait_status);
  if (WIFSIGNALED(wait_status)) return 128 + WTERMSIG(wait_status);
  return 1;
}

// In the forked child: its own process group (the terminal's SIGINT goes to
// the parent only), default signal handling (the parent may ignore or catch
// signals), SIGTERM when the parent dies, stdin from /dev/null and both
// output streams to the log; then the program. Only async-signal-safe calls.
[[noreturn]] void RunChild(char* const* argv, char* const* envp, int log_fd,
                           pid_t parent, int exec_error_fd,
                           int exit_reason_fd) {
  setpgid(0, 0);
  struct sigaction default_action = {};
  default_action.sa_handler = SIG_DFL;
  for (int defaulted : {SIGINT, SIGTERM, SIGPIPE}) {
    sigaction(defaulted, &default_action, nullptr);
  }
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  // A parent killed with SIGKILL cannot stop its children; the kernel then
  // sends SIGTERM, so a learner still writes its report. A parent that died
  // before this call would never send it: the child exits instead.
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(128 + SIGTERM);
  const int null_fd = open("/dev/null", O_RDONLY);
  if (null_fd > STDIN_FILENO) {
    dup2(null_fd, STDIN_FILENO);
    close(null_fd);
  }
  dup2(log_fd, STDOUT_FILENO);
  dup2(log_fd, STDERR_FILENO);
  // The one descriptor the program keeps across exec.
  if (exit_reason_fd >= 0) fcntl(exit_reason_fd, F_SETFD, 0);
  execve(argv[0], argv, envp);
  const int error = errno;
  ssize_t ignored = write(exec_error_fd, &error, sizeof(error));
  (void)ignored;
  _exit(127);
}

}  // namespace

absl::StatusOr<ChildProcess> ChildProcess::Spawn(const SpawnOptions& options) {
  if (options.argv.empty()) {
    return absl::InvalidArgumentError("ChildProcess::Spawn: empty argv");
  }
  const std::string name =
      options.name.empty() ? options.argv[0] : options.name;
  // Never through a link planted where the log goes.
  const int log_fd =
      open(options.log_path.c_str(),
           O_WRONLY | O_CREAT | O_APPEND | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (log_fd < 0) {
    return absl::InternalError(absl::StrCat("cannot open log ",
                                            options.log_path, " for ", name,
                                            ": ", std::strerror(errno)));
  }
  // The child reports a failed exec through this pipe; a successful exec
  // closes it (O_CLOEXEC), so the parent reads end-of-file.
  int exec_error[2];
  if (pipe2(exec_error, O_CLOEXEC) != 0) {
    const int error = errno;
    close(log_fd);
    return absl::InternalError(
        absl::StrCat("cannot start ", name, ": pipe: ", std::strerror(error)));
  }
  // Everything the child needs is prepared before fork: between fork and
  // exec it may only make async-signal-safe calls.
  std::vector<char*> argv;
  for (const std::string& arg : options.argv) {
    argv.push_back(const_cast<char*>(arg.c_str()));
  }
  argv.push_back(nullptr);
  // The child's last word (common/exit_reason.h): the parent reads what the
  // child wrote once it has ended, so the pipe never blocks either side
  // unless the child writes more than the pipe holds.
  int exit_reason[2] = {-1, -1};
  if (options.exit_reason && pipe2(exit_reason, O_CLOEXEC | O_NONBLOCK) != 0) {
    const int error = errno;
    close(log_fd);
    close(exec_error[0]);
    close(exec_error[1]);
    return absl::InternalError(
        absl::StrCat("cannot start ", name, ": pipe: ", std::strerror(error)));
  }
  std::vector<std::string> environment;
  for (char** variable = environ; *variable != nullptr; ++variable) {
    if (!absl::StartsWith(*variable, absl::StrCat(kExitReasonFd, "="))) {
      environment.push_back(*variable);
    }
  }
  if (options.exit_reason) {
    environment.push_back(absl::StrCat(kExitReasonFd, "=", exit_reason[1]));
  }
  std::vector<char*> envp;
  for (std::string& variable : environment) envp.push_back(variable.data());
  envp.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {
    close(exec_error[0]);
    RunChild(argv.data(), envp.data(), log_fd, parent, exec_error[1],
             exit_reason[1]);
  }
  const int fork_error = errno;
  close(exec_error[1]);
  close(log_fd);
  if (exit_reason[1] >= 0) close(exit_reason[1]);
  if (pid < 0) {
    if (exit_reason[0] >= 0) close(exit_reason[0]);
    close(exec_error[0]);
    return absl::InternalError(absl::StrCat(
        "cannot start ", name, ": fork: ", std::strerror(fork_error)));
  }
  int child_errno = 0;
  ssize_t got = 0;
  do {
    got = read(exec_error[0], &child_errno, sizeof(child_errno));
  } while (got < 0 && errno == EINTR);
  close(exec_error[0]);
  if (got == sizeof(child_errno)) {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (exit_reason[0] >= 0) close(exit_reason[0]);
    return absl::InternalError(absl::StrCat("cannot start ", name, " (",
                                            options.argv[0],
                                            "): ", std::strerror(child_errno)));
  }
  return ChildProcess(pid, name, options.log_path, exit_reason[0]);
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(std::exchange(other.pid_, -1)),
      exit_code_(other.exit_code_),
      name_(std::move(other.name_)),
      log_path_(std::move(other.log_path_)),
      exit_reason_fd_(std::exchange(other.exit_reason_fd_, -1)),
      exit_reason_(std::move(other.exit_reason_)) {}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
  if (this != &other) {
    if (pid_ > 0 && !exit_code_.has_value()) Stop(0.0);
    if (exit_reason_fd_ >= 0) close(exit_reason_fd_);
    pid_ = std::exchange(other.pid_, -1);
    exit_code_ = other.exit_code_;
    name_ = std::move(other.name_);
    log_path_ = std::move(other.log_path_);
    exit_reason_fd_ = std::exchange(other.exit_reason_fd_, -1);
    exit_reason_ = std::move(other.exit_reason_);
  }
  return *this;
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !exit_code_.has_value()) {
    kill(pid_, SIGKILL);
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  if (exit_reason_fd_ >= 0) close(exit_reason_fd_);
}

std::optional<int> ChildProcess::Poll() {
  if (exit_code_.has_value() || pid_ <= 0) return exit_code_;
  int status = 0;
  pid_t done = waitpid(pid_, &status, WNOHANG);
  if (done == pid_) exit_code_ = ExitCodeOf(status);
  if (done < 0 && errno == ECHILD) exit_code_ = 1;  // reaped elsewhere
  if (exit_code_.has_value()) TakeExitReason();
  return exit_code_;
}

void ChildProcess::TakeExitReason() {
  if (exit_reason_fd_ < 0) return;
  char buffer[4096];
  ssize_t got = 0;
  while ((got = read(exit_reason_fd_, buffer, sizeof(buffer))) > 0 ||
         (got < 0 && errno == EINTR)) {
    if (got > 0) exit_reason_.append(buffer, static_cast<size_t>(got));
  }
  close(exit_reason_fd_);
  exit_reason_fd_ = -1;
}

std::optional<int> ChildProcess::WaitFor(double timeout_s) {
  const double give_up = MonotonicSeconds() + timeout_s;
  while (!Poll().has_value()) {
    if (MonotonicSeconds() >= give_up) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return exit_code_;
}

void ChildProcess::Signal(int signal) {
  if (pid_ > 0 && !Poll().has_value()) kill(pid_, signal);
}

int ChildProcess::Stop(double grace_s) {
  Signal(SIGTERM);
  if (!WaitFor(grace_s).has_value()) {
    Signal(SIGKILL);
    WaitFor(1e9);
  }
  return *exit_code_;
}

std::string TailOfFile(const std::string& path, int max_lines) {
  absl::StatusOr<std::string> text = ReadFile(path);
  if (!text.ok())
    return absl::StrCat("(no log: ", text.status().message(), ")");
  std::vector<std::string> lines =
      absl::StrSplit(*text, '\n', absl::SkipEmpty());
  if (static_cast<int>(lines.size()) > max_lines) {
    lines.erase(lines.begin(), lines.end() - max_lines);
  }
  return absl::StrJoin(lines, "\n");
}

}  // namespace ponder
