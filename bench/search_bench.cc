// Search speed on every registered environment with the paper's network.
//
// The network has the paper's sizes and weights from a short training run
// (kWarmupEpisodes episodes of the local agent). Each benchmark iteration is
// one real step: `n_mcts` traces from the root, the real action, and the
// re-rooting; episodes restart when they end. The evaluator is wrapped in a
// decorator that records the evaluations, which are then timed again on
// their own, so the report separates the network's share from the tree and
// the environment:
//   items_per_second    traces per CPU second of the whole loop (search,
//                       real steps, re-rooting), one core
//   search_over_eval    search time / time of the same network evaluations
//                       run on their own (both wall time)
//   tree_env_over_eval  (search - evaluation) / evaluation; the goal for
//                       CartPole is <= 1 (tree + environment no dearer than
//                       the network)
//   episode_length      mean real steps per episode (the tree's depth scale)
//   evals_per_trace     network calls per trace (traces ending at a known
//                       terminal node evaluate nothing)
//   bytes_per_node      Mcts::MemoryBytes() / node_count() at the largest tree
// BM_SearchModeled runs the same loop with the modeled clock's stop check
// before every trace (charging the search's counts at paper2019's rates, as
// an actor under a modeled budget does), so its items_per_second against
// BM_Search's is the modeled clock's overhead; BM_ModeledStopCheck times
// the check alone, which a noisy machine measures far more precisely.
//
//   build/bench/search_bench --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "actor/episode_environments.h"
#include "agent/local_agent.h"
#include "benchmark/benchmark.h"
#include "budget/cost_profile.h"
#include "common/clock.h"
#include "common/status_macros.h"
#include "envs/registry.h"
#include "experiment/paper_defaults.h"
#include "mcts/exploration.h"
#include "mcts/mcts.h"
#include "net/network.h"

namespace ponder {
namespace {

// Passes evaluations through and keeps their inputs, so that the same
// evaluations can be timed again on their own afterwards. Timing each call
// in place would need two clock reads per evaluation, which cost about as
// much as a CartPole tree step on this VM.
class RecordingEvaluator final : public Evaluator {
 public:
  explicit RecordingEvaluator(Evaluator* inner) : inner_(inner) {}
  int observation_size() const override { return inner_->observation_size(); }
  int num_actions() const override { return inner_->num_actions(); }
  void Evaluate(absl::Span<const float> observations, int batch,
                absl::Span<float> priors, absl::Span<float> values) override {
    inner_->Evaluate(observations, batch, priors, values);
    recorded_.insert(recorded_.end(), observations.begin(), observations.end());
    batches_.push_back(batch);
  }
  int64_t calls() const { return static_cast<int64_t>(batches_.size()); }
  void Clear() {
    recorded_.clear();
    batches_.clear();
  }
  // Runs every recorded evaluation again, back to back; returns the seconds.
  // Every time here is the thread's CPU time: the machine is shared, and wall
  // time would charge other processes' slices to whichever part happened to
  // be running.
  double TimeReplay() {
    std::vector<float> priors, values;
    const double start = ThreadCpuSeconds();
    size_t offset = 0;
    for (int batch : batches_) {
      const size_t size = static_cast<size_t>(batch) * observation_size();
      priors.resize(static_cast<size_t>(batch) * num_actions());
      values.resize(batch);
      inner_->Evaluate(absl::MakeConstSpan(recorded_.data() + offset, size),
                       batch, absl::MakeSpan(priors), absl::MakeSpan(values));
      offset += size;
    }
    return ThreadCpuSeconds() - start;
  }

 private:
  Evaluator* inner_;
  std::vector<float> recorded_;
  std::vector<int> batches_;
};

// Untrained weights lose CartPole within a few steps, and the search then
// mostly revisits terminal states; a short training run gives the trees of a
// real run. Trained once per environment and reused.
constexpr int kWarmupEpisodes = 30;

absl::StatusOr<PolicyValueNetwork> TrainedNetwork(const std::string& env_name) {
  static auto* cache = new std::map<std::string, PolicyValueNetwork>();
  if (auto it = cache->find(env_name); it != cache->end()) return it->second;
  PONDER_ASSIGN_OR_RETURN(std::unique_ptr<Environment> env,
                          MakeEnvironment({env_name, {}}));
  PONDER_ASSIGN_OR_RETURN(
      PolicyValueNetwork network,
      PolicyValueNetwork::Create({.observation_size = env->observation_size(),
                                  .num_actions = env->num_actions()},
                                 /*seed=*/1));
  LocalAgentOptions options;
  options.env = {env_name, {}};
  options.episodes = kWarmupEpisodes;
  PONDER_RETURN_IF_ERROR(TrainLocalAgent(options, &network).status());
  cache->emplace(env_name, network);
  return network;
}

void BM_Search(benchmark::State& state, const std::string& env_name,
               bool modeled) {
  const int n_mcts = static_cast<int>(state.range(0));
  absl::StatusOr<EpisodeEnvironments> envs =
      MakeEpisodeEnvironments({env_name, {}});
  absl::StatusOr<ExplorationSchedule> exploration = PaperExploration(env_name);
  if (!envs.ok() || !exploration.ok()) {
    state.SkipWithError("cannot make the environment");
    return;
  }
  absl::StatusOr<PolicyValueNetwork> network = TrainedNetwork(env_name);
  if (!network.ok()) {
    state.SkipWithError(std::string(network.status().message()).c_str());
    return;
  }
  absl::StatusOr<CostProfile> profile = CostProfile::Load("paper2019");
  absl::StatusOr<ChargeRates> priced =
      profile.ok() ? profile->RatesFor(env_name, 0.0, n_mcts)
                   : profile.status();
  if (!priced.ok()) {
    state.SkipWithError(std::string(priced.status().message()).c_str());
    return;
  }
  const ChargeRates rates = *priced;
  RecordingEvaluator evaluator(&*network);
  Mcts search({}, envs->model.get(), &evaluator, /*seed=*/1);
  uint64_t episode = 0;
  auto start_episode = [&] {
    envs->real->Reset(episode++);
    return search.StartEpisode(envs->real->Save());
  };
  if (!start_episode().ok()) {
    state.SkipWithError("cannot start an episode");
    return;
  }
  evaluator.Clear();
  double search_seconds = 0.0;
  int64_t traces = 0;
  int64_t total_steps = 0;
  size_t peak_nodes = 0, peak_bytes = 0;
  for (auto _ : state) {
    const double start = ThreadCpuSeconds();
    absl::StatusOr<int> ran =
        modeled ? search.Search(n_mcts, exploration->At(total_steps),
                                [&] {
                                  return rates.Seconds(search.counts()) >=
                                         std::numeric_limits<double>::max();
                                })
                : search.Search(n_mcts, exploration->At(total_steps),
                                [] { return false; });
    search_seconds += ThreadCpuSeconds() - start;
    if (!ran.ok()) {
      state.SkipWithError(std::string(ran.status().message()).c_str());
      return;
    }
    traces += *ran;
    const int action = search.ChooseAction();
    absl::StatusOr<StepResult> step = envs->real->Step(action);
    if (!step.ok() || !search.Advance(action).ok()) {
      state.SkipWithError("stepping failed");
      return;
    }
    ++total_steps;
    if (search.node_count() > peak_nodes) {
      peak_nodes = search.node_count();
      peak_bytes = search.MemoryBytes();
    }
    if (step->terminated || envs->real->elapsed_steps() >= envs->time_limit) {
      state.PauseTiming();
      if (!start_episode().ok()) state.SkipWithError("cannot restart");
      state.ResumeTiming();
    }
  }
  // Episode starts evaluate their root outside the search; that one call per
  // episode is counted in with the search's.
  const double eval_seconds = evaluator.TimeReplay();
  state.SetItemsProcessed(traces);
  state.counters["search_over_eval"] = search_seconds / eval_seconds;
  state.counters["tree_env_over_eval"] =
      (search_seconds - eval_seconds) / eval_seconds;
  state.counters["episode_length"] =
      static_cast<double>(total_steps) / static_cast<double>(episode);
  state.counters["evals_per_trace"] =
      static_cast<double>(evaluator.calls()) / traces;
  state.counters["bytes_per_node"] =
      static_cast<double>(peak_bytes) / peak_nodes;
}

// The modeled clock's stop check alone, as an actor makes it before every
// trace: its time over a trace's (1 / BM_Search's items_per_second) is the
// overhead, measured without the noise of comparing two whole searches.
void BM_ModeledStopCheck(benchmark::State& state) {
  absl::StatusOr<CostProfile> profile = CostProfile::Load("paper2019");
  absl::StatusOr<ChargeRates> priced =
      profile.ok() ? profile->RatesFor("cartpole", 0.0, /*traces_per_step=*/8)
                   : profile.status();
  if (!priced.ok()) {
    state.SkipWithError(std::string(priced.status().message()).c_str());
    return;
  }
  const ChargeRates rates = *priced;
  OperationCounts search, acting;
  acting.real_steps = 1;
  double limit = std::numeric_limits<double>::max();
  for (auto _ : state) {
    ++search.traces;  // what a trace changes
    search.path_steps += 3;
    OperationCounts counts = search;  // EpisodePlayer::counts()
    counts += acting;
    benchmark::DoNotOptimize(rates.Seconds(counts) >= limit);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}

void RegisterAll() {
  benchmark::RegisterBenchmark("BM_ModeledStopCheck", BM_ModeledStopCheck);
  for (const bool modeled : {false, true}) {
    for (const std::string& name : EnvironmentNames()) {
      benchmark::RegisterBenchmark(
          ((modeled ? "BM_SearchModeled/" : "BM_Search/") + name).c_str(),
          BM_Search, name, modeled)
          ->Arg(8)
          ->Arg(32)
          ->Unit(benchmark::kMicrosecond);
    }
  }
}

}  // namespace
}  // namespace ponder

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  ponder::RegisterAll();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
