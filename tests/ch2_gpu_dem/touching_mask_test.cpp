// The layout of the GPU's touching masks (ch2_gpu_dem/src/gpu/touching_mask.hpp), checked on the
// host: every rank of a list has its own bit, and reading a mask's words in order, each from its
// lowest set bit up (as gather_and_integrate does), gives the touching entries in list order.
#include "src/gpu/touching_mask.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <random>
#include <set>
#include <vector>

namespace {

using pfdem::ch2::TouchingMask;

static_assert(TouchingMask::words_for(0) == 1);
static_assert(TouchingMask::words_for(64) == 1);
static_assert(TouchingMask::words_for(65) == 2);
static_assert(TouchingMask::words_for(128) == 2);
static_assert(TouchingMask::words_for(129) == 3);

TEST(TouchingMask, EachRankHasItsOwnBitAndComesBack) {
  std::set<std::pair<uint32_t, uint64_t>> seen;
  for (uint32_t rank = 0; rank < 300; ++rank) {
    const uint32_t word = TouchingMask::word_of(rank);
    const uint64_t bit = TouchingMask::bit_of(rank);
    ASSERT_EQ(std::popcount(bit), 1);
    ASSERT_LT(word, TouchingMask::words_for(rank + 1));
    ASSERT_TRUE(seen.insert({word, bit}).second) << rank;
    ASSERT_EQ(TouchingMask::rank_of(word, uint32_t(std::countr_zero(bit))), rank);
  }
}

TEST(TouchingMask, ReadsBackTheTouchingEntriesInListOrder) {
  std::mt19937 random(11);
  for (int trial = 0; trial < 20000; ++trial) {
    const uint32_t length = random() % 200;
    const uint32_t words = TouchingMask::words_for(length);
    std::vector<uint64_t> mask(words, 0);
    std::vector<uint32_t> touching;
    std::vector<uint32_t> ranks(length);
    for (uint32_t r = 0; r < length; ++r) ranks[r] = r;
    std::shuffle(ranks.begin(), ranks.end(), random);  // contact threads set bits in any order
    for (uint32_t r : ranks)
      if (random() % 3 == 0) mask[TouchingMask::word_of(r)] |= TouchingMask::bit_of(r);
    for (uint32_t r = 0; r < length; ++r)
      if (mask[TouchingMask::word_of(r)] & TouchingMask::bit_of(r)) touching.push_back(r);
    std::vector<uint32_t> read;
    for (uint32_t k = 0; k < words; ++k)
      for (uint64_t bits = mask[k]; bits != 0; bits &= bits - 1)
        read.push_back(TouchingMask::rank_of(k, uint32_t(std::countr_zero(bits))));
    ASSERT_EQ(read, touching) << "length " << length;
  }
}

}  // namespace
