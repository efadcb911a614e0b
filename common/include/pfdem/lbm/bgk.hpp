// Single-relaxation-time (BGK) collision, thesis Eq. 4.2-4.3 (D2Q9) and Eq. 5.2-5.3 (D3Q15):
//   f*_α = f_α − (f_α − f_α^eq)/τ,  f_α^eq = ρ w_α [1 + 3 e_α·u + 9/2 (e_α·u)² − 3/2 u·u],
// in lattice units (Δx = Δt = c = 1, c_s² = 1/3). The forcing term of Eq. 4.2 is guo_forcing.hpp.
#pragma once

#include <array>

#include "pfdem/core/units.hpp"

namespace pfdem::lbm {

// e_i·v over the non-zero components of e_i only: the compiler may not drop a term 0·v (it is
// −0 or NaN for some v), and these are a third of the products in D3Q15/D3Q19's collision. Where
// i is a constant (the unrolled loops of the step) the test costs nothing.
// These formulas take T = double or a pack of doubles (the step's SIMD vectors, fluid.cpp).
template <class L, class T>
inline T dot_e(int i, const std::array<T, L::dim>& v) {
  T s{};
  for (int d = 0; d < L::dim; ++d)
    if (L::c[i][d] != 0) s += static_cast<double>(L::c[i][d]) * v[d];
  return s;
}

// a·b and u·u, summed in axis order.
template <class T, std::size_t D>
inline T dot(const std::array<T, D>& a, const std::array<T, D>& b) {
  T s{};
  for (std::size_t d = 0; d < D; ++d) s += a[d] * b[d];
  return s;
}
template <class T, std::size_t D>
inline T squared(const std::array<T, D>& u) {
  return dot(u, u);
}

// Eq. 4.3 / 5.3 for direction i.
template <class L>
inline double equilibrium(int i, double rho, const std::array<double, L::dim>& u) {
  const double cu = dot_e<L>(i, u);
  return L::w[i] * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * squared(u));
}

// The same for the stored deviations f̄ = f − w (fluid.hpp), written with δρ = ρ − 1 so that no
// term of order 1 is rounded, and split into the parts even and odd in e_i: the odd part changes
// sign for the opposite direction ī (same weight), so f̄^eq_i = even + odd, f̄^eq_ī = even − odd
// and a collision computes each pair of directions once. uu = u·u. Both parts are multiplied by
// scale (the collision's ω) through the weight: with i a constant, scale·w_i is one product per
// step, not one per node.
template <class T = double>
struct EquilibriumParts {
  T even, odd;
};
template <class L, class T>
inline EquilibriumParts<T> equilibrium_parts(int i, T drho, T uu, const std::array<T, L::dim>& u,
                                             double scale = 1.0) {
  const T cu = dot_e<L>(i, u);
  const T rho = 1.0 + drho;
  const double w = scale * L::w[i];
  return {w * (drho + rho * (4.5 * cu * cu - 1.5 * uu)), (3.0 * w) * (rho * cu)};
}

template <class L>
inline double equilibrium_deviation(int i, double drho, const std::array<double, L::dim>& u) {
  const EquilibriumParts<double> p = equilibrium_parts<L>(i, drho, squared(u), u);
  return p.even + p.odd;
}

struct Bgk {
  double tau;    // relaxation time in lattice units; ν_lu = (2τ − 1)/6 (Appendix B)
  double omega;  // 1/τ, divided once here, not per node
  // Refuses τ ≤ 1/2 with an InputError naming "tau" (units::lattice_viscosity).
  explicit Bgk(double tau_) : tau(tau_), omega(1.0 / tau_) { units::lattice_viscosity(tau_); }
  double viscosity_lu() const { return units::lattice_viscosity(tau); }

  // f ← f − ω (f − f^eq(ρ, u)) = (1 − ω) f + ω f^eq, Eq. 4.2 without the force term, on the
  // deviations f̄ = f − w (the shift cancels in f − f^eq), for one pair of opposite directions i
  // and ī = L::opposite[i] from one evaluation of the equilibrium's parts (f_opposite is not
  // touched for the rest direction, ī = i). drho = ρ − 1, uu = u·u.
  template <class L, class T>
  void relax_pair(int i, T& f_i, T& f_opposite, T drho, T uu,
                  const std::array<T, L::dim>& u) const {
    const EquilibriumParts<T> p = equilibrium_parts<L>(i, drho, uu, u, omega);  // ω f^eq
    f_i = (1.0 - omega) * f_i + (p.even + p.odd);
    if (L::opposite[i] != i) f_opposite = (1.0 - omega) * f_opposite + (p.even - p.odd);
  }
};

}  // namespace pfdem::lbm
