#include "net/parameters.h"

#include <cstdint>
#include <cstring>

namespace ponder {

uint64_t HashBytes(absl::Span<const uint8_t> bytes) {
  constexpr uint64_t kPrime = 0x100000001b3ull;
  uint64_t hash = 0xcbf29ce484222325ull;
  size_t i = 0;
  for (; i + sizeof(uint64_t) <= bytes.size(); i += sizeof(uint64_t)) {
    uint64_t word;
    std::memcpy(&word, bytes.data() + i, sizeof(word));
    hash ^= word;
    hash *= kPrime;
  }
  for (; i < bytes.size(); ++i) {
    hash ^= bytes[i];
    hash *= kPrime;
  }
  return hash;
}

uint64_t Parameters::ContentHash() const {
  return HashBytes(
      absl::MakeConstSpan(reinterpret_cast<const uint8_t*>(values.data()),
                          values.size() * sizeof(float)));
}

}  // namespace ponder
