// Four-point cosine delta function of Peskin, thesis Eq. 4.11-4.12 / 5.10-5.11:
//   δ_h(a) = (1 + cos(πa/2))/4 for |a| ≤ 2, 0 otherwise;  D(r − X) = Π_axes δ_h((x_a − X_a)/h)/h^d.
// It spreads the Lagrangian force density to the 4 (2D: 4², 3D: 4³) nearest nodes. Its weights
// sum to 1 for any X, so the force spread on the fluid equals the force taken from the body.
// Along a wall or open axis the nodes outside the box are dropped and the remaining weights
// rescaled to sum 1: a point near a wall still gives the fluid exactly what the body loses.
#pragma once

#include <cmath>
#include <numbers>

#include "pfdem/ibm/stencil.hpp"

namespace pfdem::ibm {

// How a point within two spacings of a wall spreads its force (DESIGN §5.3 leaves it open):
//  renormalize: the nodes beyond the wall are dropped and the kept δ_h weights rescaled to sum 1
//    (cosine_delta_stencil), so the fluid gets all that the body loses;
//  absorb: the kept nodes keep their plain weights (Eq. 4.11 / 5.11) and the part beyond the
//    wall is left to the wall (a crude image of the point). A point at the wall then does not
//    pile its force onto the first row of nodes, which made the momentum-exchange feedback
//    unstable under a disc pressed into the floor (ch4 sediment_504 at t = 44 s, Mach 0.31).
enum class WallSpreading { renormalize, absorb };

inline double cosine_delta(double a) {
  return std::abs(a) <= 2.0 ? 0.25 * (1.0 + std::cos(0.5 * std::numbers::pi * a)) : 0.0;
}

// Plain weights δ_h(i − X) of the nodes i = ⌊X⌋ − 1 … ⌊X⌋ + 2 (lattice units, h = 1) along an
// axis of n nodes; along a wall or open axis the nodes outside the box are dropped, and `sum`
// receives the total of the kept weights (1 away from the faces). The 1/h^d of Eq. 4.11 is 1 in
// lattice units.
inline AxisStencil<4> cosine_delta_weights(double x_lu, int n, bool periodic, double& sum) {
  AxisStencil<4> s;
  const double base = std::floor(x_lu);
  const int first = static_cast<int>(base) - 1;
  // The four nodes sit at a = i − X = −1 − t, −t, 1 − t, 2 − t (t = X − ⌊X⌋), where
  // cos(πa/2) = −sin(πt/2), cos(πt/2), sin(πt/2), −cos(πt/2): one sine and one cosine per axis.
  const double half_pi_t = 0.5 * std::numbers::pi * (x_lu - base);
  const double sn = std::sin(half_pi_t), cs = std::cos(half_pi_t);
  const double weight[4] = {0.25 * (1.0 - sn), 0.25 * (1.0 + cs), 0.25 * (1.0 + sn),
                            0.25 * (1.0 - cs)};
  sum = 0.0;
  for (int k = 0; k < 4; ++k) {
    const int i = first + k;
    if (!periodic && (i < 0 || i >= n)) continue;
    s.node[s.size] = periodic ? wrap(i, n) : i;
    s.weight[s.size] = weight[k];
    sum += s.weight[s.size++];
  }
  return s;
}

// The same weights rescaled to sum 1 (the renormalized stencil of the module comment).
inline AxisStencil<4> cosine_delta_stencil(double x_lu, int n, bool periodic) {
  double sum;
  AxisStencil<4> s = cosine_delta_weights(x_lu, n, periodic, sum);
  for (int k = 0; k < s.size; ++k) s.weight[k] /= sum;
  return s;
}

}  // namespace pfdem::ibm
