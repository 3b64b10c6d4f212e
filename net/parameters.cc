#include "net/parameters.h"

#include <cstdint>

#include "common/checksum.h"

namespace ponder {

uint64_t ContentHashOf(absl::Span<const float> values) {
  return Checksum64(
      absl::MakeConstSpan(reinterpret_cast<const uint8_t*>(values.data()),
                          values.size() * sizeof(float)));
}

uint64_t Parameters::ContentHash() const { return ContentHashOf(values); }

}  // namespace ponder
