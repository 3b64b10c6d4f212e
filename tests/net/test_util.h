// Networks and deterministic synthetic training samples for the net/ tests.
//
//   PolicyValueNetwork network = MakeNetwork(options, /*seed=*/1);
//   std::vector<Sample> samples = RandomSamples(options, 8, /*seed=*/3);
//   trainer.Update(Pointers(samples));
#ifndef PONDER_TESTS_NET_TEST_UTIL_H_
#define PONDER_TESTS_NET_TEST_UTIL_H_

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "common/sample.h"
#include "gtest/gtest.h"
#include "net/network.h"

namespace ponder {

inline PolicyValueNetwork MakeNetwork(const NetworkOptions& options,
                                      uint64_t seed) {
  absl::StatusOr<PolicyValueNetwork> network =
      PolicyValueNetwork::Create(options, seed);
  EXPECT_TRUE(network.ok()) << network.status();
  return *std::move(network);
}

// Observations ~ N(0, 1), values ~ N(0, 1), policies a normalised random
// positive vector (one-hot when `one_hot`).
inline std::vector<Sample> RandomSamples(const NetworkOptions& options,
                                         int count, uint64_t seed,
                                         bool one_hot = false) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal;
  std::uniform_real_distribution<float> uniform(0.05f, 1.0f);
  std::vector<Sample> samples(count);
  for (Sample& sample : samples) {
    for (int i = 0; i < options.observation_size; ++i) {
      sample.observation.push_back(normal(rng));
    }
    float total = 0.0f;
    for (int a = 0; a < options.num_actions; ++a) {
      sample.policy.push_back(uniform(rng));
      total += sample.policy.back();
    }
    for (float& p : sample.policy) p /= total;
    if (one_hot) {
      const int best = static_cast<int>(rng() % options.num_actions);
      for (int a = 0; a < options.num_actions; ++a) {
        sample.policy[a] = a == best ? 1.0f : 0.0f;
      }
    }
    sample.value = normal(rng);
  }
  return samples;
}

inline std::vector<const Sample*> Pointers(const std::vector<Sample>& samples) {
  std::vector<const Sample*> pointers;
  for (const Sample& sample : samples) pointers.push_back(&sample);
  return pointers;
}

}  // namespace ponder

#endif  // PONDER_TESTS_NET_TEST_UTIL_H_
