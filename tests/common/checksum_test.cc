#include "common/checksum.h"

#include <cstdint>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "gtest/gtest.h"

namespace ponder {
namespace {

std::vector<uint8_t> Pattern(size_t size) {
  std::vector<uint8_t> bytes(size);
  for (size_t i = 0; i < size; ++i)
    bytes[i] = static_cast<uint8_t>(i * 37 + 11);
  return bytes;
}

// Sizes on both sides of each of XXH3's input-length code paths (<= 16,
// <= 128, <= 240 bytes, longer) and of its 64-byte stripes.
TEST(ChecksumTest, EverySingleBitFlipChangesIt) {
  for (size_t size : {1, 3, 8, 16, 17, 64, 128, 129, 240, 241, 1024, 1027}) {
    std::vector<uint8_t> bytes = Pattern(size);
    const uint64_t original = Checksum64(bytes);
    std::set<uint64_t> seen = {original};
    for (size_t bit = 0; bit < 8 * size; ++bit) {
      bytes[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
      seen.insert(Checksum64(bytes));
      bytes[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    }
    // Each flip gave a checksum of its own, none the original's.
    EXPECT_EQ(seen.size(), 8 * size + 1) << size << " bytes";
  }
}

// The case the word-wise FNV-1a missed: two odd-indexed floats (each the
// high half of a 64-bit word) change sign.
TEST(ChecksumTest, SignFlipsOfTwoOddIndexedFloatsChangeIt) {
  std::vector<float> values(64);
  for (size_t i = 0; i < values.size(); ++i) values[i] = 0.25f * i - 3.0f;
  auto checksum = [&values] {
    return Checksum64(
        absl::MakeConstSpan(reinterpret_cast<const uint8_t*>(values.data()),
                            values.size() * sizeof(float)));
  };
  const uint64_t original = checksum();
  values[1] = -values[1];
  values[3] = -values[3];
  EXPECT_NE(checksum(), original);
  values[3] = -values[3];
  values[41] = -values[41];
  EXPECT_NE(checksum(), original);
}

TEST(ChecksumTest, StringAndByteSpansAgree) {
  const std::string text("env\0cartpole\0", 13);
  EXPECT_EQ(Checksum64(text),
            Checksum64(absl::MakeConstSpan(
                reinterpret_cast<const uint8_t*>(text.data()), text.size())));
  EXPECT_NE(Checksum64("ab"), Checksum64("ba"));
}

TEST(ChecksumTest, StreamedPiecesSumAsTheWhole) {
  const std::string whole = "time_s,return\n" + std::string(5000, 'x') + "\n";
  StreamingChecksum64 streamed;
  EXPECT_EQ(streamed.Digest(), Checksum64(""));
  for (size_t at = 0; at < whole.size(); at += 300) {
    streamed.Update(absl::string_view(whole).substr(at, 300));
    EXPECT_EQ(streamed.Digest(), Checksum64(whole.substr(0, at + 300)));
  }
  StreamingChecksum64 moved = std::move(streamed);
  moved.Update("more");
  EXPECT_EQ(moved.Digest(), Checksum64(whole + "more"));
}

}  // namespace
}  // namespace ponder
