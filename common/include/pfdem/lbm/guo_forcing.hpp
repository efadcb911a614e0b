// Guo, Zheng & Shi (2002) forcing, thesis Eq. 4.9 / 5.8, with the half-force velocity shift
// ρu = Σ f_α e_α + F/2 (text after Eq. 4.12). The source added to the collision (the F_b δt of
// Eq. 4.2) is
//   S_α = (1 − 1/(2τ)) w_α [3 (e_α − u) + 9 (e_α·u) e_α]·F.
// The thesis prints 3(e_α·u) in the first term; Guo's (and the correct, second-order) term is
// 3(e_α − u), which gives Σ S_α = 0 and Σ S_α e_α = (1 − 1/(2τ)) F.
#pragma once

#include <array>

#include "pfdem/lbm/bgk.hpp"

namespace pfdem::lbm {

struct GuoForcing {
  double prefactor;  // 1 − 1/(2τ)
  explicit GuoForcing(double tau) : prefactor(1.0 - 0.5 / tau) {}

  // Velocity with the half-force shift, u = (Σ f e + F/2)/ρ. T: double or a pack of doubles.
  template <int Dim, class T>
  static std::array<T, Dim> velocity(T rho, const std::array<T, Dim>& momentum,
                                     const std::array<T, Dim>& force) {
    const T inverse = 1.0 / rho;  // one division per node, not one per component
    std::array<T, Dim> u;
    for (int d = 0; d < Dim; ++d) u[d] = (momentum[d] + 0.5 * force[d]) * inverse;
    return u;
  }

  // S_i (Eq. 4.9 with Guo's 3(e − u)); uf = u·F, the same for every direction of a node.
  template <class L, class T>
  T source(int i, const std::array<T, L::dim>& u, const std::array<T, L::dim>& force,
           T uf) const {
    const T cu = dot_e<L>(i, u), cf = dot_e<L>(i, force);
    return prefactor * L::w[i] * (3.0 * (cf - uf) + 9.0 * cu * cf);
  }
};

}  // namespace pfdem::lbm
