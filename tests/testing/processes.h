// Finds processes by what /proc says and waits for them, for the
// end-to-end tests that kill part of a run and check what is left: every
// descendant of a process, the one whose command line holds given
// arguments, whether one still runs, until a condition holds or every one
// has ended.
//
//   ASSERT_TRUE(WaitUntil(run, [&] { return fs::exists(out); }));
//   std::vector<pid_t> family = DescendantsOf(run.pid());
//   std::optional<pid_t> actor = FindProcess({"--actor_name=actor-1", e});
//   EXPECT_TRUE(AllEnd(family));
#ifndef PONDER_TESTS_TESTING_PROCESSES_H_
#define PONDER_TESTS_TESTING_PROCESSES_H_

#include <signal.h>
#include <sys/types.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "common/file_util.h"
#include "experiment/child_process.h"
#include "rundir/run_reader.h"
#include "tests/testing/sanitizers.h"

namespace ponder {

// Whether process `pid` of this host exists and has not ended: a zombie
// (ended, not yet reaped by its parent) has ended.
inline bool ProcessRuns(int64_t pid) {
  if (pid <= 0) return false;
  // Signal 0 only asks whether the process exists; EPERM means it does.
  if (kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return false;
  absl::StatusOr<std::string> stat =
      ReadFile(absl::StrCat("/proc/", pid, "/stat"));
  // Without /proc kill's answer stands; with it, the process just ended.
  if (!stat.ok()) return access("/proc/self/stat", F_OK) != 0;
  // "PID (COMMAND) STATE ...", and COMMAND may hold spaces or parentheses.
  const size_t close = stat->rfind(')');
  return close == std::string::npos || close + 2 >= stat->size() ||
         (*stat)[close + 2] != 'Z';
}

// Every process of this host.
inline std::vector<pid_t> AllProcesses() {
  std::vector<pid_t> pids;
  std::error_code error;
  for (const auto& entry :
       std::filesystem::directory_iterator("/proc", error)) {
    int pid = 0;
    if (absl::SimpleAtoi(entry.path().filename().string(), &pid)) {
      pids.push_back(pid);
    }
  }
  return pids;
}

// The parent of `pid`, or nullopt if it has gone.
inline std::optional<pid_t> ParentOf(pid_t pid) {
  absl::StatusOr<std::string> stat =
      ReadFile(absl::StrCat("/proc/", pid, "/stat"));
  if (!stat.ok()) return std::nullopt;
  // "PID (COMMAND) STATE PPID ...", and COMMAND may hold spaces.
  const size_t close = stat->rfind(')');
  if (close == std::string::npos) return std::nullopt;
  const std::vector<std::string> fields =
      absl::StrSplit(stat->substr(close + 2), ' ');
  int parent = 0;
  if (fields.size() < 2 || !absl::SimpleAtoi(fields[1], &parent)) {
    return std::nullopt;
  }
  return parent;
}

// The children, grandchildren, ... of `pid` as they are now.
inline std::vector<pid_t> DescendantsOf(pid_t pid) {
  std::vector<pid_t> found = {pid};
  for (size_t i = 0; i < found.size(); ++i) {
    for (pid_t candidate : AllProcesses()) {
      if (ParentOf(candidate) == found[i]) found.push_back(candidate);
    }
  }
  found.erase(found.begin());
  return found;
}

// The first process whose command line holds every one of `args`.
inline std::optional<pid_t> FindProcess(const std::vector<std::string>& args) {
  for (pid_t pid : AllProcesses()) {
    absl::StatusOr<std::string> cmdline =
        ReadFile(absl::StrCat("/proc/", pid, "/cmdline"));
    if (!cmdline.ok()) continue;
    const std::vector<std::string> argv = absl::StrSplit(*cmdline, '\0');
    bool all = true;
    for (const std::string& arg : args) {
      all = all && std::find(argv.begin(), argv.end(), arg) != argv.end();
    }
    if (all) return pid;
  }
  return std::nullopt;
}

// A deadline for what must happen, never a claim about speed.
inline constexpr double kPatienceS = 120.0 * kHangGuardScale;

// Polls until `condition()` holds; false if `process` ended first or
// patience ran out.
template <typename Condition>
bool WaitUntil(ChildProcess& process, Condition condition) {
  const absl::Time give_up = absl::Now() + absl::Seconds(kPatienceS);
  while (!condition()) {
    if (process.Poll().has_value() || absl::Now() > give_up) return false;
    process.WaitFor(0.05);
  }
  return true;
}

// Polls until every one of `pids` has ended (ProcessRuns says no); false if
// patience ran out.
inline bool AllEnd(const std::vector<pid_t>& pids) {
  const absl::Time give_up = absl::Now() + absl::Seconds(kPatienceS);
  for (pid_t pid : pids) {
    while (ProcessRuns(pid)) {
      if (absl::Now() > give_up) return false;
      absl::SleepFor(absl::Milliseconds(50));
    }
  }
  return true;
}

}  // namespace ponder

#endif  // PONDER_TESTS_TESTING_PROCESSES_H_
