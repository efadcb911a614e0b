// One momentum-exchange IBM coupling pass (thesis §4.1.2 / §5.1.2), for the full IBM and the
// PIBM alike; call it once per LBM step before Fluid::step():
//   1. f_α(X_l) by Lagrange interpolation (Eq. 4.6 / 5.5) of the stored post-streaming f;
//   2. g(X_l) by momentum exchange with U_BC (Eq. 4.7-4.8 / 5.6-5.7);
//   3. F(r) += Σ_l g(X_l) D(r − X_l) w_l on the fluid (Eq. 4.10 / 5.9; w_l = Δs_l or A_p) with
//      the cosine delta (Eq. 4.11-4.12 / 5.10-5.11), where Fluid::step() applies it by Guo
//      forcing (Eq. 4.9);
//   4. on each body F_T = −Σ_l g(X_l) w_l (Eq. 4.13-4.14 / 5.12) and
//      T_T = Σ_l (X_l − X_p) × (−g(X_l) w_l) (Eq. 4.15; zero for a PIBM point at its centre).
// The spread force and the body loads cancel to round-off (the delta weights sum to 1).
// Forces are accumulated into the fluid's force field: clear it first (Fluid::clear_force_field)
// when several point sets (IBM spheres and PIBM particles, ch5) act in the same step.
// Lattice units in and out; see lbm/force_units.hpp for SI.
#pragma once

#include <vector>

#include "pfdem/core/vec.hpp"
#include "pfdem/ibm/cosine_delta.hpp"
#include "pfdem/ibm/lagrange_interpolation.hpp"
#include "pfdem/ibm/lagrangian_points.hpp"
#include "pfdem/ibm/momentum_exchange.hpp"
#include "pfdem/lbm/fluid.hpp"

namespace pfdem::ibm {

template <int Dim>
struct BodyLoad {
  Vec<Dim> force_lu = Vec<Dim>::Zero();
  Angular<Dim> torque_lu = zero_angular<Dim>();
};

template <class L>
std::array<AxisStencil<4>, L::dim> delta_stencils(const lbm::Fluid<L>& fluid,
                                                  const Vec<L::dim>& x_lu) {
  std::array<AxisStencil<4>, L::dim> axes;
  for (int a = 0; a < L::dim; ++a)
    axes[a] = cosine_delta_stencil(x_lu[a], fluid.grid().n[a], fluid.boundaries().periodic(a));
  return axes;
}

// The spreading stencil of a point at x_lu; `kept` is set to the fraction of its force that
// reaches the fluid (1 with renormalize), the rest belongs to the walls.
template <class L>
std::array<AxisStencil<4>, L::dim> spreading_stencils(const lbm::Fluid<L>& fluid, const Vec<L::dim>& x_lu,
                                                      WallSpreading mode, double& kept) {
  kept = 1.0;
  if (mode == WallSpreading::renormalize) return delta_stencils(fluid, x_lu);
  std::array<AxisStencil<4>, L::dim> axes;
  for (int a = 0; a < L::dim; ++a) {
    const bool periodic = fluid.boundaries().periodic(a);
    if (periodic) {
      axes[a] = cosine_delta_stencil(x_lu[a], fluid.grid().n[a], true);
      continue;
    }
    double sum;
    axes[a] = cosine_delta_weights(x_lu[a], fluid.grid().n[a], false, sum);
    kept *= sum;
  }
  return axes;
}

// Steps 1-4 above for every point; returns the load on each of `bodies` bodies (ids 0..bodies−1).
template <class L>
std::vector<BodyLoad<L::dim>> apply_momentum_exchange(lbm::Fluid<L>& fluid,
                                                      const LagrangianPoints<L::dim>& points,
                                                      int bodies) {
  constexpr int dim = L::dim;
  std::vector<BodyLoad<dim>> loads(bodies);
  for (std::size_t l = 0; l < points.size(); ++l) {
    const Vec<dim> g = momentum_exchange_force_density<L>(
        interpolate_populations(fluid, points.position[l]), points.velocity[l]);
    const Vec<dim> spread = g * points.weight[l];
    for_each_node(fluid.grid(), delta_stencils(fluid, points.position[l]),
                  [&](std::size_t cell, double d) { fluid.add_force(cell, spread * d); });
    BodyLoad<dim>& load = loads[points.body[l]];
    load.force_lu -= spread;
    load.torque_lu += cross(points.offset[l], Vec<dim>(-spread));
  }
  return loads;
}

}  // namespace pfdem::ibm
