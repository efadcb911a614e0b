// The touching flags of a contact list (one byte per entry, 0 or 1, as contact_forces writes
// them) as bits, so that gather_and_integrate can load a whole list's flags in a few 64-bit words
// and then load only the results of the entries that touch. Host and device code: the unit test
// checks it on the host (tests/ch2_gpu_dem/flag_bits_test.cpp).
#pragma once

#include <cstdint>

#include "pfdem/core/host_device.hpp"

namespace pfdem::ch2 {

// The eight bytes of `word` as eight bits, byte j (bits 8j..8j+7) → bit j, from each byte's
// lowest bit. One multiplication: the lowest bit of byte j, at bit 8j, times 2^(56 − 7j) lands
// at bit 56 + j; the other partial products fall at 56 + j + 7(j − k) for k ≠ j, never in bits
// 56–63, and no two of them share a bit, so nothing carries.
PFDEM_HD constexpr uint32_t flag_bits(uint64_t word) {
  return uint32_t(((word & 0x0101010101010101ull) * 0x0102040810204080ull) >> 56);
}

// Bit i: whether entry first + i touches, for i < count ≤ 56, from `words`, the aligned 64-bit
// words of the flag bytes that hold entries first .. first + count − 1 (at most 8: first / 8 up
// to (first + count − 1) / 8). Bytes of the words outside those entries are masked off.
PFDEM_HD constexpr uint64_t list_bits(const uint64_t (&words)[8], uint32_t first, uint32_t count) {
  uint64_t bits = 0;
  for (uint32_t k = 0; k < 8; ++k) bits |= uint64_t(flag_bits(words[k])) << (8 * k);
  return (bits >> (first % 8)) & ((1ull << count) - 1);
}

}  // namespace pfdem::ch2
