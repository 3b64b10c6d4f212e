// Environment step and snapshot costs, one benchmark per registered
// environment (so a newly registered one appears without edits here), and
// the example plugins (examples/): plugin:cartpole is the built-in CartPole
// bit for bit behind the plugin ABI, so Step/cartpole against
// Step/plugin:cartpole is what calling through the ABI costs, and the
// pure-Python CartPole through the Python bridge
// (tests/pybridge/cartpole_env.py; python-cartpole snapshots by get_state,
// python-cartpole-deepcopy by copy.deepcopy): against Step/cartpole, the
// bridge's cost per step.
//
//   env_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Step/<env>: one episode of Step() with pseudo-random actions per iteration;
// items/s is steps per second. SaveRestore/<env>: one Save()
// and one Restore() of a mid-episode state, the cost a tree search pays per
// simulated step.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "benchmark/benchmark.h"
#include "envs/registry.h"
#include "pybridge/python_environment.h"

namespace ponder {
namespace {

std::unique_ptr<Environment> MakeOrDie(benchmark::State& state,
                                       const std::string& name) {
  absl::StatusOr<std::unique_ptr<Environment>> env =
      MakeEnvironment({name, {}});
  if (!env.ok()) {
    state.SkipWithError(std::string(env.status().message()).c_str());
    return nullptr;
  }
  return std::move(*env);
}

// One iteration is one whole episode replayed from the same post-reset
// snapshot (restoring is cheap next to an episode), so reset costs stay out
// of the step rate.
void BM_Step(benchmark::State& state, const std::string& name) {
  std::unique_ptr<Environment> env = MakeOrDie(state, name);
  if (env == nullptr) return;
  std::mt19937_64 rng(1);
  env->Reset(1);
  const Snapshot start = env->Save();
  int64_t steps = 0;
  for (auto _ : state) {
    if (!env->Restore(start).ok()) {
      state.SkipWithError("restore failed");
      return;
    }
    while (true) {
      absl::StatusOr<StepResult> step =
          env->Step(static_cast<int>(rng() % env->num_actions()));
      ++steps;
      if (!step.ok() || step->terminated || step->truncated) break;
    }
  }
  state.SetItemsProcessed(steps);
}

void BM_SaveRestore(benchmark::State& state, const std::string& name) {
  std::unique_ptr<Environment> env = MakeOrDie(state, name);
  if (env == nullptr) return;
  env->Reset(1);
  for (int i = 0; i < 3; ++i) {
    if (!env->Step(0).ok()) break;
  }
  for (auto _ : state) {
    Snapshot snapshot = env->Save();
    benchmark::DoNotOptimize(snapshot);
    absl::Status status = env->Restore(snapshot);
    benchmark::DoNotOptimize(status);
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace
}  // namespace ponder

int main(int argc, char** argv) {
  ponder::RegisterPythonEnvironments();
  std::vector<std::pair<std::string, std::string>> environments;
  for (const std::string& name : ponder::EnvironmentNames()) {
    environments.push_back({name, name});
  }
  for (const char* plugin : {"cartpole", "catch"}) {
    environments.push_back(
        {std::string("plugin:") + plugin,
         std::string("plugin:" PONDER_EXAMPLES_DIR "/") + plugin + ".so"});
  }
  const std::string python_cartpole =
      std::string("python:") + PONDER_PYBRIDGE_TEST_DIR + "/cartpole_env.py:";
  environments.push_back({"python-cartpole", python_cartpole + "CartPole"});
  environments.push_back(
      {"python-cartpole-deepcopy", python_cartpole + "DeepCopiedCartPole"});
  for (const auto& [label, name] : environments) {
    benchmark::RegisterBenchmark(("Step/" + label).c_str(), ponder::BM_Step,
                                 name);
    benchmark::RegisterBenchmark(("SaveRestore/" + label).c_str(),
                                 ponder::BM_SaveRestore, name);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
