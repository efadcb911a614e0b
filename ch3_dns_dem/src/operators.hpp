// Symmetry-preserving second-order operators on the staggered grid (Verstappen & Veldman,
// J. Comput. Phys. 187, 2003; thesis Eq. 3.2):  Ω du/dt + C(u)u + Du − Mᵀp = 0,  Mu = 0.
//
//   M  (divergence)   cell: Σ_faces ±u_f A_f;  here divided by the cell volume: div_h = Ω_c⁻¹M.
//   −Mᵀ (gradient)    face: A_f (p_c+ − p_c−) = Ω grad_h p, so grad_h = −Ω⁻¹Mᵀ and the Laplacian
//                     of Eq. 3.3 is L = −MΩ⁻¹Mᵀ = Ω_c div_h grad_h.
//   C(u) (convection) through each face f of a velocity control volume the mass flux F_f is the
//                     mean of the two pressure-cell fluxes it lies between, and the transported
//                     value is the mean of the two neighbours. Only the off-diagonal part
//                     F_f φ_nb / 2 is kept, so C = −Cᵀ holds exactly for any u (the diagonal
//                     ½ΣF_f = ½(Mu)_avg vanishes anyway for a discretely solenoidal u): the
//                     convective term neither creates nor destroys discrete kinetic energy.
//   D  (diffusion)    −ν times the 7-point Laplacian, with ghosts −φ behind the no-slip walls;
//                     symmetric positive definite.
//
// Each operator is a PFDEM_HD function of one grid point, over raw pointers and the Grid's index
// arithmetic: the CPU loops (operators.cpp, time_integration.cpp) and the CUDA kernels
// (gpu/gpu_dns.cu) call the same code. Values are per unit volume (Ω⁻¹ applied), i.e. in m/s².
#pragma once

#include <cmath>

#include "fields.hpp"
#include "pfdem/core/host_device.hpp"

namespace pfdem::ch3 {

// (Ω⁻¹C(u)u) at u(i,j,k): x-momentum convected by the staggered mass fluxes.
PFDEM_HD double convection_u(const Grid& g, const double* u, const double* v, const double* w,
                           size_t n) {
  const size_t sj = g.stride_j(), sk = g.stride_k();
  const double fe = u[n] + u[n + 1], fw = u[n - 1] + u[n];
  const double fn = v[n - 1 + sj] + v[n + sj], fs = v[n - 1] + v[n];
  const double ft = w[n - 1 + sk] + w[n + sk], fb = w[n - 1] + w[n];
  return 0.25 * ((fe * u[n + 1] - fw * u[n - 1]) * g.idx + (fn * u[n + sj] - fs * u[n - sj]) * g.idy +
                 (ft * u[n + sk] - fb * u[n - sk]) * g.idz);
}

PFDEM_HD double convection_v(const Grid& g, const double* u, const double* v, const double* w,
                           size_t n) {
  const size_t sj = g.stride_j(), sk = g.stride_k();
  const double fe = u[n + 1 - sj] + u[n + 1], fw = u[n - sj] + u[n];
  const double fn = v[n] + v[n + sj], fs = v[n - sj] + v[n];
  const double ft = w[n - sj + sk] + w[n + sk], fb = w[n - sj] + w[n];
  return 0.25 * ((fe * v[n + 1] - fw * v[n - 1]) * g.idx + (fn * v[n + sj] - fs * v[n - sj]) * g.idy +
                 (ft * v[n + sk] - fb * v[n - sk]) * g.idz);
}

PFDEM_HD double convection_w(const Grid& g, const double* u, const double* v, const double* w,
                           size_t n) {
  const size_t sj = g.stride_j(), sk = g.stride_k();
  const double fe = u[n + 1 - sk] + u[n + 1], fw = u[n - sk] + u[n];
  const double fn = v[n + sj - sk] + v[n + sj], fs = v[n - sk] + v[n];
  const double ft = w[n] + w[n + sk], fb = w[n - sk] + w[n];
  return 0.25 * ((fe * w[n + 1] - fw * w[n - 1]) * g.idx + (fn * w[n + sj] - fs * w[n - sj]) * g.idy +
                 (ft * w[n + sk] - fb * w[n - sk]) * g.idz);
}

// 7-point Laplacian of any staggered component (ghosts carry the wall conditions).
PFDEM_HD double laplacian(const Grid& g, const double* f, size_t n) {
  const size_t sj = g.stride_j(), sk = g.stride_k();
  return (f[n + 1] - 2.0 * f[n] + f[n - 1]) * (g.idx * g.idx) +
         (f[n + sj] - 2.0 * f[n] + f[n - sj]) * (g.idy * g.idy) +
         (f[n + sk] - 2.0 * f[n] + f[n - sk]) * (g.idz * g.idz);
}

// div_h u = Ω_c⁻¹(Mu) at cell (i,j,k) [1/s].
PFDEM_HD double divergence(const Grid& g, const double* u, const double* v, const double* w,
                         size_t n) {
  return (u[n + 1] - u[n]) * g.idx + (v[n + g.stride_j()] - v[n]) * g.idy +
         (w[n + g.stride_k()] - w[n]) * g.idz;
}

// Gershgorin row sum of Ω⁻¹C(u) at cell (i,j,k): Σ_d (|u_d−| + |u_d+|)/(2Δx_d) [1/s]; its maximum
// over the cells bounds the spectral radius (convective_bound below).
PFDEM_HD double convective_row_sum(const Grid& g, const double* u, const double* v,
                                   const double* w, size_t n) {
  return (fabs(u[n]) + fabs(u[n + 1])) / (2 * g.dx) +
         (fabs(v[n]) + fabs(v[n + g.stride_j()])) / (2 * g.dy) +
         (fabs(w[n]) + fabs(w[n + g.stride_k()])) / (2 * g.dz);
}

// Ω⁻¹C(u)u and ν times the Laplacian, each on the unknowns of every component (tests, MMS).
void apply_convection(const Grid& g, const Velocity& vel, Velocity& out, const Threads& threads);
void apply_laplacian(const Grid& g, const Velocity& vel, Velocity& out, const Threads& threads);
// div_h u on every cell, into a padded cell field.
void apply_divergence(const Grid& g, const Velocity& vel, Field& div, const Threads& threads);

// Discrete kinetic energy ½ uᵀΩu over the unknowns [m⁵/s²] and the inner product aᵀΩb.
double kinetic_energy(const Grid& g, const Velocity& vel, const Threads& threads);
double inner_product(const Grid& g, const Velocity& a, const Velocity& b, const Threads& threads);
// max |div_h u| over the cells [1/s].
double max_divergence(const Grid& g, const Velocity& vel, const Threads& threads);
// max |u| over the unknowns [m/s].
double max_velocity(const Grid& g, const Velocity& vel, const Threads& threads);

// Upper bound of the spectral radius of Ω⁻¹C(u) (Gershgorin: the largest absolute row sum of
// the staggered operator is at most the largest cell value of Σ_d (|u_d−| + |u_d+|)/(2Δx_d)).
double convective_bound(const Grid& g, const Velocity& vel, const Threads& threads);
// Spectral radius bound of Ω⁻¹D (Gershgorin): 4ν(1/Δx² + 1/Δy² + 1/Δz²).
double diffusive_bound(const Grid& g, double nu);

}  // namespace pfdem::ch3
