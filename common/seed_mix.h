// Derives independent seeds from one seed, for the parts of a run that each
// draw their own random numbers (network, search, resets, shuffles).
//
//   std::mt19937_64 search_rng(MixSeed(seed, /*stream=*/1));
#ifndef PONDER_COMMON_SEED_MIX_H_
#define PONDER_COMMON_SEED_MIX_H_

#include <cstdint>

namespace ponder {

// splitmix64's finaliser over seed + golden-ratio step * (stream + 1): nearby
// seeds and streams give unrelated results.
inline uint64_t MixSeed(uint64_t seed, uint64_t stream) {
  uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The learner's streams, far from the actors' (actor i draws from streams
// 2i and 2i + 1): network initialisation and replay shuffling must not share
// one.
inline constexpr uint64_t kLearnerNetworkStream = uint64_t{1} << 62;
inline constexpr uint64_t kLearnerReplayStream = kLearnerNetworkStream + 1;

}  // namespace ponder

#endif  // PONDER_COMMON_SEED_MIX_H_
