// Draws for the planning rules that are the same on every standard library
// (std::uniform_real_distribution is not), so a seed gives the same run on
// any build.
//
//   std::mt19937_64 rng(seed);
//   if (OpenUnitUniform(rng) < p) ...  // probability p
#ifndef PONDER_PLANNING_RANDOM_DRAWS_H_
#define PONDER_PLANNING_RANDOM_DRAWS_H_

#include <random>

namespace ponder {

// Uniform in the open interval (0, 1), from the top 53 bits of one draw:
// never 0, so log(u) is finite.
inline double OpenUnitUniform(std::mt19937_64& rng) {
  return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
}

}  // namespace ponder

#endif  // PONDER_PLANNING_RANDOM_DRAWS_H_
