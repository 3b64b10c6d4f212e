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

// 64-bit FNV-1a (offset basis 0xcbf29ce484222325, prime 0x100000001b3) over
// `bytes`, one byte at a time.
uint64_t Fnv1a64(absl::Span<const uint8_t> bytes);

struct Parameters {
  uint64_t version = 0;       // bumped by every training step
  std::vector<float> values;  // layout: see net/network.h

  // Fnv1a64 over the bytes of `values` in order, as stored in memory (IEEE
  // float32, little-endian on the hosts we build for). `version` is not
  // included: equal weights hash equal whatever their version.
  uint64_t ContentHash() const;
};

}  // namespace ponder

#endif  // PONDER_NET_PARAMETERS_H_
