// The one 64-bit checksum of the tree: weights messages and checkpoints
// (net/), the settings an actor must share with its learner
// (settings/experiment_config.h) and snapshot owner tags (envs/options.h).
//
//   uint64_t sum = Checksum64(bytes);  // a span of bytes or a string_view
//
// It is XXH3-64 (libxxhash, seed 0): every input bit affects every output
// bit, so flipped bits change it (short of a 1 in 2^64 accident). The
// word-wise FNV-1a it replaced could not see some: flipping the sign of an
// odd-indexed float only toggled that hash's top bit, so two such flips
// cancelled out. XXH3 runs at memory speed, so the learner and every actor
// can hash each weights message. Not cryptographic: it detects accidents,
// not tampering. Given bytes hash the same on every host and build.
#ifndef PONDER_COMMON_CHECKSUM_H_
#define PONDER_COMMON_CHECKSUM_H_

#include <cstdint>

#include "absl/strings/string_view.h"
#include "absl/types/span.h"

namespace ponder {

uint64_t Checksum64(absl::Span<const uint8_t> bytes);
uint64_t Checksum64(absl::string_view bytes);

}  // namespace ponder

#endif  // PONDER_COMMON_CHECKSUM_H_
