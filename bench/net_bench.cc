// Policy/value network speed: forward (batch 1 and 16) and an Adam training
// step (batch 16) for the paper's three shapes, with achieved GFLOP/s (the
// "GFLOP" counter, per CPU second) and the share of this machine's
// single-core fp32 peak for the instruction set the binary was built for
// (pct_of_peak; peaks from ../shared/spec/toolchain.md).
//
// FLOPs counted: 2 * in * out per dense layer per sample for a forward pass;
// an update adds 2 * in * out for the weight gradient of every layer
// and 2 * in * out for the input gradient of every layer but the first.
// Activations, softmax, loss and the Adam update are not counted.
//
//   build/bench/net_bench --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
#include <cstdint>
#include <random>
#include <vector>

#include "benchmark/benchmark.h"
#include "common/sample.h"
#include "net/network.h"
#include "net/trainer.h"

namespace ponder {
namespace {

struct Shape {
  const char* name;
  NetworkOptions options;
};

// The paper's networks: 2 x 256 ELU on each task's observation and actions.
const Shape kShapes[] = {
    {"cartpole", {.observation_size = 4, .num_actions = 2}},
    {"mountaincar", {.observation_size = 2, .num_actions = 3}},
    {"racecar", {.observation_size = 2, .num_actions = 9}},
};

// Single-core fp32 FMA peak for the instruction set this binary targets.
constexpr double kPeakGflops =
#if defined(__AVX512F__)
    228.0;
#elif defined(__AVX2__) && defined(__FMA__)
    114.0;
#else
    55.0;
#endif

double ForwardFlops(const PolicyValueNetwork& network) {
  double flops = 0.0;
  for (const DenseLayer& layer : network.layout().layers) {
    flops += 2.0 * layer.inputs * layer.outputs;
  }
  return flops;
}

double TrainingFlops(const PolicyValueNetwork& network) {
  const DenseLayer& first = network.layout().layers.front();
  return 3.0 * ForwardFlops(network) - 2.0 * first.inputs * first.outputs;
}

void SetFlopCounters(benchmark::State& state, double flops_per_iteration) {
  state.counters["GFLOP"] =
      benchmark::Counter(flops_per_iteration * 1e-9,
                         benchmark::Counter::kIsIterationInvariantRate);
  state.counters["pct_of_peak"] =
      benchmark::Counter(flops_per_iteration * 1e-9 * 100.0 / kPeakGflops,
                         benchmark::Counter::kIsIterationInvariantRate);
}

std::vector<float> RandomValues(size_t count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal;
  std::vector<float> values(count);
  for (float& value : values) value = normal(rng);
  return values;
}

// Args: shape index, batch size.
void BM_Evaluate(benchmark::State& state) {
  const Shape& shape = kShapes[state.range(0)];
  const int batch = static_cast<int>(state.range(1));
  PolicyValueNetwork network =
      *PolicyValueNetwork::Create(shape.options, /*seed=*/1);
  const std::vector<float> observations = RandomValues(
      static_cast<size_t>(batch) * shape.options.observation_size, 2);
  std::vector<float> priors(static_cast<size_t>(batch) *
                            shape.options.num_actions);
  std::vector<float> values(batch);
  for (auto _ : state) {
    network.Evaluate(observations, batch, absl::MakeSpan(priors),
                     absl::MakeSpan(values));
    benchmark::DoNotOptimize(priors.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel(shape.name);
  state.SetItemsProcessed(state.iterations() * batch);
  SetFlopCounters(state, ForwardFlops(network) * batch);
}
BENCHMARK(BM_Evaluate)->ArgsProduct({{0, 1, 2}, {1, 16}});

// Args: shape index; batch 16, the paper's minibatch.
void BM_Update(benchmark::State& state) {
  const Shape& shape = kShapes[state.range(0)];
  constexpr int kBatch = 16;
  PolicyValueNetwork network =
      *PolicyValueNetwork::Create(shape.options, /*seed=*/1);
  Trainer trainer(TrainerOptions(), &network);
  std::vector<Sample> samples(kBatch);
  for (int s = 0; s < kBatch; ++s) {
    samples[s].observation = RandomValues(shape.options.observation_size, s);
    samples[s].policy.assign(shape.options.num_actions,
                             1.0f / shape.options.num_actions);
    samples[s].value = 0.5f;
  }
  std::vector<const Sample*> batch;
  for (const Sample& sample : samples) batch.push_back(&sample);
  for (auto _ : state) {
    benchmark::DoNotOptimize(trainer.Update(batch));
  }
  state.SetLabel(shape.name);
  state.SetItemsProcessed(state.iterations() * kBatch);
  SetFlopCounters(state, TrainingFlops(network) * kBatch);
}
BENCHMARK(BM_Update)->DenseRange(0, 2);

}  // namespace
}  // namespace ponder

BENCHMARK_MAIN();
