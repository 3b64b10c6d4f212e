#include "common/checksum.h"

#include <xxhash.h>

namespace ponder {

uint64_t Checksum64(absl::Span<const uint8_t> bytes) {
  return XXH3_64bits(bytes.data(), bytes.size());
}

uint64_t Checksum64(absl::string_view bytes) {
  return XXH3_64bits(bytes.data(), bytes.size());
}

}  // namespace ponder
