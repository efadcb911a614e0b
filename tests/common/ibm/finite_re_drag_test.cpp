// Drag on a disc at finite Reynolds number, in the frame of a disc settling on the centreline of
// a channel 8 diameters wide (the geometry of the ch4 cavity_settling case): the disc is fixed,
// the side walls and the inflow move with the far-field speed U, the outflow is open. The
// momentum-exchange IBM (common/ibm) must give the same drag as an independent boundary method in
// the same LBM, link-wise halfway bounce-back on the disc's staircase (Ladd 1994; momentum
// exchange 2 f_i e_i per cut link), to 8 % at d = 10 h (measured 5.4 %; 1.8 % at d = 16 h: the
// diffuse interface makes the IBM disc look slightly larger, a first-order error). Together with the Stokes-flow test
// (cylinder_drag_test) this checks the IBM where inertia matters. At Re = 17.31 both give
// C_D ≈ 2.9 (d = 16 h: IBM 2.91, bounce-back 2.86); the force balance of a disc settling at
// the Wan & Turek Re_max = 17.31 in the same channel with Δρ/ρ_f = 0.25 would need C_D = 2.01
// (ch4_lbm_ibm_dem/README.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "pfdem/ibm/immersed_boundary.hpp"
#include "pfdem/lbm/d2q9.hpp"

namespace {

using namespace pfdem::ibm;
using namespace pfdem::lbm;

constexpr double reynolds = 17.31;
constexpr double speed = 0.05;  // lattice units, Ma 0.087

// Steady drag coefficient F/(½ρU²d) of a fixed disc of d nodes, IBM or bounce-back.
double channel_drag(int d, bool ibm, int steps) {
  const int width = 8 * d, length = 24 * d;
  const double tau = 0.5 + 3.0 * speed * d / reynolds;
  Boundaries<2> b;
  b.set(0, 0, BoundaryType::wall, {speed, 0.0}).set(0, 1, BoundaryType::open);
  b.set(1, 0, BoundaryType::wall, {speed, 0.0}).set(1, 1, BoundaryType::wall, {speed, 0.0});
  Fluid<D2Q9> fluid(Grid<2>({length, width}), tau, b, 2);
  fluid.initialise(1.0, pfdem::Vec2(speed, 0.0));
  const double cx = 6.0 * d - 0.5 + 0.13, cy = 0.5 * width - 0.5, r = 0.5 * d;

  LagrangianPoints<2> points;
  add_circle(points, 0, r, 0.29);
  std::vector<RigidBody<2>> disc(1);
  disc[0].centre_lu = pfdem::Vec2(cx, cy);
  points.update(disc);

  struct Link {
    std::size_t fluid_cell, solid_cell;
    int i;  // from the fluid node into the disc
  };
  std::vector<Link> links;
  const auto& g = fluid.grid();
  auto solid = [&](int x, int y) { return std::hypot(x - cx, y - cy) < r; };
  for (int y = 0; y < width; ++y)
    for (int x = 0; x < length; ++x) {
      if (solid(x, y)) continue;
      for (int i = 1; i < D2Q9::q; ++i) {
        const int xs = x + D2Q9::c[i][0], ys = y + D2Q9::c[i][1];
        if (solid(xs, ys)) links.push_back({g.index({x, y}), g.index({xs, ys}), i});
      }
    }
  const std::size_t cells = g.cells();
  double drag = 0.0;
  std::vector<double> f;
  for (int s = 0; s < steps; ++s) {
    if (ibm) {
      fluid.clear_force_field();
      drag = apply_momentum_exchange(fluid, points, 1)[0].force_lu.x();
      fluid.step();
    } else {
      // After streaming, the population a fluid node pushed into the disc is reflected back to
      // it (halfway bounce-back on a resting disc); the nodes inside are never read.
      fluid.step();
      f.assign(fluid.populations().begin(), fluid.populations().end());
      drag = 0.0;
      for (const Link& l : links) {
        const int o = D2Q9::opposite[l.i];
        const double out = f[l.i * cells + l.solid_cell] + D2Q9::w[l.i];  // stored as f − w
        f[o * cells + l.fluid_cell] = out - D2Q9::w[o];
        drag += 2.0 * out * D2Q9::c[l.i][0];
      }
      fluid.set_populations(f);
    }
  }
  return drag / (0.5 * speed * speed * d);
}

TEST(FiniteReDrag, IbmMatchesBounceBackInTheSettlingChannel) {
  const int d = 10, steps = 5000;  // 5000 steps = 25 d of flow: steady to 0.3 %
  const double c_ibm = channel_drag(d, true, steps), c_bb = channel_drag(d, false, steps);
  const double required = 2.0 * 0.25 * 9.81 * 0.25 * M_PI * 0.0025 / (0.0692 * 0.0692);
  std::printf("disc in the settling channel (W = 8 d), Re = %.2f, d = %d h: C_D IBM %.3f, "
              "bounce-back %.3f (difference %.1f %%); a disc settling at Re = 17.31 with "
              "drho/rho = 0.25 needs C_D = %.2f\n",
              reynolds, d, c_ibm, c_bb, 100.0 * (c_ibm / c_bb - 1.0), required);
  EXPECT_NEAR(c_ibm / c_bb, 1.0, 0.08);
  // Both well above the unbounded cylinder's C_D ≈ 2.2 at this Re (walls add drag).
  EXPECT_GT(c_ibm, 2.4);
  EXPECT_GT(c_bb, 2.4);
}

}  // namespace
