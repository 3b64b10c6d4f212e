// The one 64-bit checksum of the tree: weights messages and checkpoints
// (net/), the settings an actor must share with its learner
// (settings/experiment_config.h) and snapshot owner tags (envs/options.h).
//
//   uint64_t sum = Checksum64(bytes);  // a span of bytes or a string_view
//   StreamingChecksum64 file;           // the same sum, taken piece by piece
//   file.Update(header); file.Update(row);
//   uint64_t so_far = file.Digest();    // == Checksum64(header + row)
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
#include <memory>

#include "absl/strings/string_view.h"
#include "absl/types/span.h"

namespace ponder {

uint64_t Checksum64(absl::Span<const uint8_t> bytes);
uint64_t Checksum64(absl::string_view bytes);

// Checksum64 of everything given to Update, in order, at any point: for a
// file that grows (rundir/run_writer.h's CSVs).
class StreamingChecksum64 {
 public:
  StreamingChecksum64();
  StreamingChecksum64(StreamingChecksum64&&) noexcept;
  StreamingChecksum64& operator=(StreamingChecksum64&&) noexcept;
  ~StreamingChecksum64();

  void Update(absl::string_view bytes);
  uint64_t Digest() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace ponder

#endif  // PONDER_COMMON_CHECKSUM_H_
