// Runs the real `ponder` binary (PONDER_BINARY) from a test and returns its
// exit code and output, for the end-to-end tests of `ponder run`, `sweep`
// and `plot`.
//
//   PonderResult result = RunPonder({"run", "--n_mcts=0"}, dir);
//   EXPECT_EQ(result.exit_code, 2);
#ifndef PONDER_TESTS_TESTING_PONDER_PROCESS_H_
#define PONDER_TESTS_TESTING_PONDER_PROCESS_H_

#include <filesystem>
#include <string>
#include <vector>

#include "common/file_util.h"
#include "experiment/child_process.h"
#include "gtest/gtest.h"
#include "tests/testing/sanitizers.h"

namespace ponder {

struct PonderResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// `log_dir` receives the output as ponder-<n>.log (it must exist).
inline PonderResult RunPonder(std::vector<std::string> args,
                              const std::string& log_dir) {
  static int calls = 0;
  const std::string log =
      log_dir + "/ponder-" + std::to_string(++calls) + ".log";
  args.insert(args.begin(), PONDER_BINARY);
  absl::StatusOr<ChildProcess> child =
      ChildProcess::Spawn({.argv = args, .log_path = log, .name = "ponder"});
  EXPECT_TRUE(child.ok()) << child.status();
  if (!child.ok()) return {};
  PonderResult result;
  result.exit_code = *child->WaitFor(600.0 * kHangGuardScale);
  result.output = ReadFile(log).value_or("");
  return result;
}

// A fresh, empty folder under the test's temporary directory.
inline std::string FreshDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/ponder_e2e/" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace ponder

#endif  // PONDER_TESTS_TESTING_PONDER_PROCESS_H_
