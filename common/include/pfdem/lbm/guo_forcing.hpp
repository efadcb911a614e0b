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

  // Velocity with the half-force shift, u = (Σ f e + F/2)/ρ.
  template <int Dim>
  static std::array<double, Dim> velocity(double rho, const std::array<double, Dim>& momentum,
                                          const std::array<double, Dim>& force) {
    std::array<double, Dim> u;
    for (int d = 0; d < Dim; ++d) u[d] = (momentum[d] + 0.5 * force[d]) / rho;
    return u;
  }

  // f_α ← f_α + S_α (Eq. 4.9 with Guo's 3(e − u)).
  template <class L>
  void add_source(std::array<double, L::q>& f, const std::array<double, L::dim>& u,
                  const std::array<double, L::dim>& force) const {
    double uf = 0.0;
    for (int d = 0; d < L::dim; ++d) uf += u[d] * force[d];
#pragma GCC unroll 32
    for (int i = 0; i < L::q; ++i) {
      const double cu = dot_e<L>(i, u), cf = dot_e<L>(i, force);
      f[i] += prefactor * L::w[i] * (3.0 * (cf - uf) + 9.0 * cu * cf);
    }
  }
};

}  // namespace pfdem::lbm
