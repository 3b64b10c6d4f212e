#include "common/checksum.h"

#include <xxhash.h>

namespace ponder {

uint64_t Checksum64(absl::Span<const uint8_t> bytes) {
  return XXH3_64bits(bytes.data(), bytes.size());
}

uint64_t Checksum64(absl::string_view bytes) {
  return XXH3_64bits(bytes.data(), bytes.size());
}

struct StreamingChecksum64::State {
  State() : xxh3(XXH3_createState()) { XXH3_64bits_reset(xxh3); }
  ~State() { XXH3_freeState(xxh3); }
  State(const State&) = delete;
  State& operator=(const State&) = delete;
  XXH3_state_t* xxh3;
};

StreamingChecksum64::StreamingChecksum64() : state_(new State) {}
StreamingChecksum64::StreamingChecksum64(StreamingChecksum64&&) noexcept =
    default;
StreamingChecksum64& StreamingChecksum64::operator=(
    StreamingChecksum64&&) noexcept = default;
StreamingChecksum64::~StreamingChecksum64() = default;

void StreamingChecksum64::Update(absl::string_view bytes) {
  XXH3_64bits_update(state_->xxh3, bytes.data(), bytes.size());
}

uint64_t StreamingChecksum64::Digest() const {
  return XXH3_64bits_digest(state_->xxh3);
}

}  // namespace ponder
