// The network's weights as one flat float buffer, with a version and a hash.
//
// This is what the learner ships to actors and what a checkpoint stores. The
// layout of `values` is documented in net/network.h; `version` counts training
// steps so receivers can tell newer parameters from older ones cheaply.
//
//   Parameters p = network.parameters();
//   uint64_t before = p.ContentHash();
//   PONDER_RETURN_IF_ERROR(other_network.SetParameters(p));
#ifndef PONDER_NET_PARAMETERS_H_
#define PONDER_NET_PARAMETERS_H_

#include <cstdint>
#include <vector>

#include "absl/types/span.h"

namespace ponder {

// A 64-bit FNV-1a-style hash (offset basis 0xcbf29ce484222325, prime
// 0x100000001b3) taken over `bytes` eight at a time as little-endian words,
// then over the trailing bytes one at a time. Word steps make hashing the
// 271 KB of paper-sized weights about ten times cheaper than byte steps; the
// learner and every actor hash each weights message.
uint64_t HashBytes(absl::Span<const uint8_t> bytes);

struct Parameters {
  uint64_t version = 0;       // bumped by every training step
  std::vector<float> values;  // layout: see net/network.h

  // HashBytes over the bytes of `values` in order, as stored in memory (IEEE
  // float32, little-endian on the hosts we build for). `version` is not
  // included: equal weights hash equal whatever their version.
  uint64_t ContentHash() const;
};

}  // namespace ponder

#endif  // PONDER_NET_PARAMETERS_H_
