// The network's weights as one flat float buffer, with a version and a
// content hash.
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

// Checksum64 (common/checksum.h) of the bytes of `values` in order, as
// stored in memory (IEEE float32, little-endian on the hosts we build for).
uint64_t ContentHashOf(absl::Span<const float> values);

struct Parameters {
  uint64_t version = 0;       // bumped by every update
  std::vector<float> values;  // layout: see net/network.h

  // ContentHashOf(values). `version` is not included: equal weights hash
  // equal whatever their version.
  uint64_t ContentHash() const;
};

}  // namespace ponder

#endif  // PONDER_NET_PARAMETERS_H_
