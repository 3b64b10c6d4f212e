// Seeded draws for environment resets.
//
// Resets use std::mt19937_64 seeded with the reset seed, not gym's numpy
// generator, so a seed does not give gym's initial state; the reference
// trajectories give their initial states explicitly (Environment::ResetTo).
// The conversion to [0, 1) is written out here instead of using
// std::uniform_real_distribution, whose algorithm differs between standard
// libraries.
//
//   std::mt19937_64 rng(seed);
//   double x = UniformDouble(&rng, -0.05, 0.05);
#ifndef PONDER_ENVS_SEEDING_H_
#define PONDER_ENVS_SEEDING_H_

#include <random>

namespace ponder {

// Uniform in [0, 1) with 53 random bits.
inline double Uniform01(std::mt19937_64* rng) {
  return static_cast<double>((*rng)() >> 11) * 0x1.0p-53;
}

// Uniform in [low, high).
inline double UniformDouble(std::mt19937_64* rng, double low, double high) {
  return low + (high - low) * Uniform01(rng);
}

}  // namespace ponder

#endif  // PONDER_ENVS_SEEDING_H_
