// Macroscopic moments of one node's populations: density ρ = Σ f_α (Eq. 4.5) and momentum
// Σ f_α e_α (Eq. 4.4); the velocity with the half-force shift is GuoForcing::velocity.
#pragma once

#include <array>

namespace pfdem::lbm {

// Both are summed over the pairs of opposite directions (i, ī), f_i + f_ī and f_i − f_ī: half
// as many dependent additions in a row as a sum over i (the step's collision waits on them), and
// one difference per pair serves every component of the momentum (e_ī = −e_i). partial_moments
// takes the directions i in [first, last) and their opposites (which must lie in the same range);
// f(i) returns population i.
template <class L, class T = double>
struct Moments {
  T density;                       // Σ f
  std::array<T, L::dim> momentum;  // Σ f e
};
// T: double, or a pack of doubles (the step's SIMD vectors, fluid.cpp).
template <class L, int first, int last, class T = double, class Populations>
inline Moments<L, T> partial_moments(const Populations& f) {
  static_assert([] {
    for (int i = first; i < last; ++i)
      if (L::opposite[i] < first || L::opposite[i] >= last) return false;
    return true;
  }(), "a direction and its opposite must lie in the same range");
  Moments<L, T> m{};
#pragma GCC unroll 32
  for (int i = first; i < last; ++i) {
    const int o = L::opposite[i];
    if (o == i) m.density += f(i);
    if (o <= i) continue;
    const T a = f(i), b = f(o);
    m.density += a + b;
    for (int d = 0; d < L::dim; ++d)
      if (L::c[i][d] != 0) m.momentum[d] += static_cast<double>(L::c[i][d]) * (a - b);  // no 0·f terms (bgk.hpp, dot_e)
  }
  return m;
}

template <class L>
inline double density(const std::array<double, L::q>& f) {
  return partial_moments<L, 0, L::q>([&](int i) { return f[i]; }).density;
}

template <class L>
inline std::array<double, L::dim> momentum(const std::array<double, L::q>& f) {
  return partial_moments<L, 0, L::q>([&](int i) { return f[i]; }).momentum;
}

}  // namespace pfdem::lbm
