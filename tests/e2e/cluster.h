// A learner and actors as real `ponder` processes (PONDER_BINARY), for the
// distributed system's end-to-end tests.
//
//   Cluster cluster("sync_two");
//   cluster.StartLearner({"--actors=2", "--budget=3s"});
//   cluster.StartActor({});
//   cluster.StartActor({});
//   EXPECT_EQ(cluster.WaitLearner(), 0);
//   Json summary = cluster.ReadJson("summary.json");
//
// As under `ponder run`, the learner binds tcp://127.0.0.1:* and
// StartLearner waits for the endpoint it publishes in the run directory;
// actors started later connect there. An actor that must start before its
// learner needs an endpoint known in advance: UseEndpoint() first.
#ifndef PONDER_TESTS_E2E_CLUSTER_H_
#define PONDER_TESTS_E2E_CLUSTER_H_

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/clock.h"
#include "common/file_util.h"
#include "common/json.h"
#include "experiment/child_process.h"
#include "gtest/gtest.h"
#include "tests/testing/sanitizers.h"

namespace ponder {

class Cluster {
 public:
  explicit Cluster(const std::string& name)
      : dir_(::testing::TempDir() + "/ponder_distributed/" + name) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_ + "/logs");
  }

  // Empty until StartLearner has read the published endpoint, unless set
  // with UseEndpoint().
  const std::string& endpoint() const { return endpoint_; }
  std::string run_dir() const { return dir_ + "/run"; }
  // An ipc:// endpoint in the test's folder: nothing else can take it.
  std::string IpcEndpoint() const { return "ipc://" + dir_ + "/learner.ipc"; }

  // The learner will bind `endpoint` rather than tcp://127.0.0.1:*.
  void UseEndpoint(const std::string& endpoint) {
    endpoint_ = endpoint;
    fixed_endpoint_ = true;
  }

  // Learners started from now on run under `ulimit -n open_files` (soft
  // and hard), as on a host with that limit.
  void LimitLearnerOpenFiles(int open_files) {
    learner_open_files_ = open_files;
  }

  // A later learner (a resumed run) replaces the first: learner(),
  // WaitLearner() and LearnerLog() then mean it.
  // `refused`: the learner is expected to exit at once, publishing nothing.
  void StartLearner(std::vector<std::string> args, bool refused = false) {
    const bool publishes = !fixed_endpoint_;
    if (publishes) {
      // A dead learner's endpoint file must not be taken for the new one's.
      std::filesystem::remove(run_dir() + "/endpoint");
      endpoint_.clear();
    }
    args.insert(
        args.begin(),
        {"learner", "--bind=" + (publishes ? "tcp://127.0.0.1:*" : endpoint_),
         "--out=" + run_dir()});
    if (learner_open_files_ > 0) {
      // The shell execs the learner: it keeps the pid.
      args.insert(args.begin(), {"-c",
                                 absl::StrCat("ulimit -n ", learner_open_files_,
                                              " && exec \"$0\" \"$@\""),
                                 PONDER_BINARY});
    }
    learner_.push_back(Spawn(
        learner_.empty() ? "learner" : absl::StrCat("learner", learner_.size()),
        std::move(args), learner_open_files_ > 0 ? "/bin/sh" : PONDER_BINARY));
    if (publishes && !refused) AwaitEndpoint();
  }
  // Returns the actor's position, for WaitActor and ActorLog.
  int StartActor(std::vector<std::string> args) {
    args.insert(args.begin(),
                {"actor", "--connect=" + endpoint_, "--connect_timeout=30s"});
    actors_.push_back(
        Spawn(absl::StrCat("actor", actors_.size()), std::move(args)));
    return static_cast<int>(actors_.size()) - 1;
  }

  // Exit codes (-1 if the process did not end within the timeout).
  int WaitLearner(double timeout_s = 60) {
    return Wait(&learner_.back(), timeout_s);
  }
  int WaitActor(int i, double timeout_s = 30) {
    return Wait(&actors_.at(i), timeout_s);
  }
  ChildProcess& learner() { return learner_.back(); }
  ChildProcess& actor(int i) { return actors_.at(i); }

  // The learner's peak resident memory so far (VmHWM), -1 once it is gone.
  int64_t LearnerPeakRssKiB() {
    const std::string status =
        ReadFile(absl::StrCat("/proc/", learner().pid(), "/status"))
            .value_or("");
    const size_t at = status.find("VmHWM:");
    long long kib = -1;
    if (at != std::string::npos) {
      std::sscanf(status.c_str() + at, "VmHWM: %lld kB", &kib);
    }
    return kib;
  }

  std::string LearnerLog() const { return Log(learner_.back()); }
  std::string ActorLog(int i) const { return Log(actors_.at(i)); }

  Json ReadJson(const std::string& name) const {
    absl::StatusOr<std::string> text = ReadFile(run_dir() + "/" + name);
    EXPECT_TRUE(text.ok()) << text.status();
    absl::StatusOr<Json> json = ParseJson(text.value_or("null"));
    EXPECT_TRUE(json.ok()) << json.status();
    return json.value_or(Json());
  }
  std::string ReadText(const std::string& name) const {
    return ReadFile(run_dir() + "/" + name).value_or("");
  }

 private:
  // Reads the endpoint the learner publishes (docs/run_directory.md).
  void AwaitEndpoint() {
    const double give_up = MonotonicSeconds() + 60.0 * kHangGuardScale;
    while (MonotonicSeconds() < give_up && !learner().Poll().has_value()) {
      std::string line = ReadText("endpoint");
      if (!line.empty() && line.back() == '\n') {
        line.pop_back();
        endpoint_ = line;
        return;
      }
      learner().WaitFor(0.01);
    }
    ADD_FAILURE() << "the learner published no endpoint:\n" << LearnerLog();
  }

  ChildProcess Spawn(const std::string& name, std::vector<std::string> args,
                     const std::string& binary = PONDER_BINARY) {
    args.insert(args.begin(), binary);
    absl::StatusOr<ChildProcess> child =
        ChildProcess::Spawn({.argv = args,
                             .log_path = dir_ + "/logs/" + name + ".log",
                             .name = name});
    EXPECT_TRUE(child.ok()) << child.status();
    return std::move(child).value();
  }
  static int Wait(ChildProcess* child, double timeout_s) {
    return child->WaitFor(timeout_s * kHangGuardScale).value_or(-1);
  }
  static std::string Log(const ChildProcess& child) {
    return ReadFile(child.log_path()).value_or("");
  }

  std::string dir_;
  std::string endpoint_;
  bool fixed_endpoint_ = false;
  int learner_open_files_ = 0;  // 0: the test's own limit
  std::vector<ChildProcess> learner_;
  std::vector<ChildProcess> actors_;
};

}  // namespace ponder

#endif  // PONDER_TESTS_E2E_CLUSTER_H_
