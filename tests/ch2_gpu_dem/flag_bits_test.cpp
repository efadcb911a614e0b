// The touching flags of the GPU gather as bits (ch2_gpu_dem/src/gpu/flag_bits.hpp), checked on
// the host against a byte-by-byte reading, with bytes other than 0 and 1 beside the flags.
#include "src/gpu/flag_bits.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

namespace {

using pfdem::ch2::flag_bits;
using pfdem::ch2::list_bits;

static_assert(flag_bits(0) == 0);
static_assert(flag_bits(0x0101010101010101ull) == 0xff);
static_assert(flag_bits(0x0100000000000001ull) == 0x81);
static_assert(flag_bits(0x00000000000000feull) == 0);  // only each byte's lowest bit counts

TEST(FlagBits, EachByteBecomesItsBit) {
  std::mt19937_64 random(7);
  for (int trial = 0; trial < 100000; ++trial) {
    const uint64_t word = random();
    uint32_t expected = 0;
    for (int j = 0; j < 8; ++j) expected |= uint32_t((word >> (8 * j)) & 1u) << j;
    ASSERT_EQ(flag_bits(word), expected) << std::hex << word;
  }
}

TEST(FlagBits, ListBitsReadOnlyTheListsEntries) {
  std::mt19937 random(11);
  std::vector<uint8_t> bytes(8 * 64);
  for (int trial = 0; trial < 20000; ++trial) {
    for (auto& b : bytes) b = uint8_t(random());  // flags of other lists, and padding
    const uint32_t first = random() % 400, count = 1 + random() % 56;
    for (uint32_t i = 0; i < count; ++i) bytes[first + i] = uint8_t(random() % 2);
    uint64_t words[8] = {};
    const uint32_t used = (first % 8 + count + 7) / 8;
    ASSERT_LE(used, 8u);
    std::memcpy(words, bytes.data() + 8 * (first / 8), 8 * used);
    const uint64_t bits = list_bits(words, first, count);
    for (uint32_t i = 0; i < 64; ++i)
      ASSERT_EQ((bits >> i) & 1u, i < count ? bytes[first + i] : 0u)
          << "first " << first << ", count " << count << ", bit " << i;
  }
}

}  // namespace
