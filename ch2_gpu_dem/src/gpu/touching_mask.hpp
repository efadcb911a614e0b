// Which entries of a particle's contact list touch in a step, as bits: bit r % 64 of word r / 64
// of the particle's mask is entry r of its list (r: the entry's rank, its place in the list).
// contact_forces sets the bits of the pairs that touch (atomic OR: the threads of a particle's
// other pairs set bits in the same word), and gather_and_integrate reads the mask in the same
// round of loads as the particle's own state, then loads the results of the touching entries
// only, in rank order (DemSystem's summation order), and clears the mask for the next step. Host
// and device code: the unit test checks the layout on the host
// (tests/ch2_gpu_dem/touching_mask_test.cpp).
#pragma once

#include <cstdint>

#include "pfdem/core/host_device.hpp"

namespace pfdem::ch2 {

struct TouchingMask {
  static constexpr uint32_t kBitsPerWord = 64;
  // Words per particle for lists of up to `longest` entries (at least one).
  PFDEM_HD static constexpr uint32_t words_for(uint32_t longest) {
    return longest <= kBitsPerWord ? 1u : (longest + kBitsPerWord - 1) / kBitsPerWord;
  }
  PFDEM_HD static constexpr uint32_t word_of(uint32_t rank) { return rank / kBitsPerWord; }
  PFDEM_HD static constexpr uint64_t bit_of(uint32_t rank) {
    return uint64_t(1) << (rank % kBitsPerWord);
  }
  // The rank of bit `bit` (0–63) of word `word`: the inverse of word_of and bit_of.
  PFDEM_HD static constexpr uint32_t rank_of(uint32_t word, uint32_t bit) {
    return word * kBitsPerWord + bit;
  }
};

}  // namespace pfdem::ch2
