// Interpolation of the populations to a Lagrangian point, thesis Eq. 4.6 (2D, 9 nodes) and
// Eq. 5.4-5.5 (3D, 27 nodes): per axis the quadratic Lagrange polynomial through three nodes,
//   f_α(X) = Σ_ijk l_i(X) l_j(Y) l_k(Z) f_α(x_ijk),  l_i(X) = Π_{m≠i} (X − x_m)/(x_i − x_m).
// (The thesis calls it third order; three nodes make it exact for quadratics.) The nodes are the
// nearest one and its two neighbours; along a wall or open axis the three are shifted inward, so a
// point closer than one spacing to a wall uses a one-sided (still quadratic) stencil, and a point
// in the half spacing between the last node and the wall takes the last node's value.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "pfdem/core/vec.hpp"
#include "pfdem/ibm/stencil.hpp"
#include "pfdem/lbm/fluid.hpp"

namespace pfdem::ibm {

inline AxisStencil<3> lagrange_stencil(double x_lu, int n, bool periodic) {
  AxisStencil<3> s;
  // Along a wall or open axis a point beyond the first or last node (closer than half a spacing
  // to the wall) takes that node's value: extrapolating there (weights up to 1.9) makes the
  // momentum-exchange feedback unstable when a disc almost touches a wall (gondret_bounce).
  if (!periodic) x_lu = std::clamp(x_lu, 0.0, double(n - 1));
  int first = static_cast<int>(std::lround(x_lu)) - 1;
  if (!periodic) first = std::clamp(first, 0, n - 3);
  s.size = 3;
  for (int k = 0; k < 3; ++k) {
    double w = 1.0;
    for (int m = 0; m < 3; ++m)
      if (m != k) w *= (x_lu - (first + m)) / (k - m);
    s.node[k] = periodic ? wrap(first + k, n) : first + k;
    s.weight[k] = w;
  }
  return s;
}

template <class L>
std::array<AxisStencil<3>, L::dim> lagrange_stencils(const lbm::Fluid<L>& fluid,
                                                     const Vec<L::dim>& x_lu) {
  std::array<AxisStencil<3>, L::dim> axes;
  for (int a = 0; a < L::dim; ++a)
    axes[a] = lagrange_stencil(x_lu[a], fluid.grid().n[a], fluid.boundaries().periodic(a));
  return axes;
}

// f_α(X) for every direction α, Eq. 4.6 / 5.5.
template <class L>
std::array<double, L::q> interpolate_populations(const lbm::Fluid<L>& fluid,
                                                 const Vec<L::dim>& x_lu) {
  std::array<double, L::q> f{};
  for_each_node(fluid.grid(), lagrange_stencils(fluid, x_lu), [&](std::size_t cell, double w) {
    for (int i = 0; i < L::q; ++i) f[i] += w * fluid.population(i, cell);
  });
  return f;
}

}  // namespace pfdem::ibm
