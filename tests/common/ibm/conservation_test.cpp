// The IBM coupling is conservative: the force spread on the fluid is minus the force on the
// bodies to round-off (also for points next to a wall), and one Guo-forced step changes the fluid
// momentum of a periodic box by exactly the spread force.
#include <gtest/gtest.h>

#include <cstdio>

#include "pfdem/ibm/immersed_boundary.hpp"
#include "pfdem/lbm/d2q9.hpp"
#include "pfdem/lbm/d3q15.hpp"

namespace {

using namespace pfdem::ibm;
using namespace pfdem::lbm;

template <class L>
void check(const Boundaries<L::dim>& bc, LagrangianPoints<L::dim> points,
           std::vector<RigidBody<L::dim>> bodies, const char* what) {
  constexpr int dim = L::dim;
  std::array<int, dim> n;
  n.fill(24);
  Fluid<L> fluid(Grid<dim>(n), 0.7, bc);
  for (std::size_t c = 0; c < fluid.grid().cells(); ++c) {
    pfdem::Vec<dim> u = pfdem::Vec<dim>::Zero();
    u[0] = 0.01 * std::sin(0.3 * c);
    fluid.set_equilibrium(c, 1.0 + 0.01 * std::cos(0.2 * c), u);
  }
  points.update(bodies);
  fluid.clear_force_field();
  const auto loads = apply_momentum_exchange(fluid, points, static_cast<int>(bodies.size()));
  pfdem::Vec<dim> on_fluid = pfdem::Vec<dim>::Zero(), on_bodies = pfdem::Vec<dim>::Zero();
  for (std::size_t c = 0; c < fluid.grid().cells(); ++c) on_fluid += fluid.force(c);
  for (const auto& l : loads) on_bodies += l.force_lu;
  const double balance = (on_fluid + on_bodies).norm() / on_bodies.norm();
  const pfdem::Vec<dim> p0 = fluid.total_momentum();
  fluid.step();
  const double step_error = (fluid.total_momentum() - p0 - on_fluid).norm() / on_fluid.norm();
  std::printf("%s %s: |F_fluid + F_bodies|/|F_bodies| = %.2e", L::name, what, balance);
  EXPECT_LT(balance, 1e-13);
  bool periodic = true;
  for (int a = 0; a < dim; ++a) periodic = periodic && bc.periodic(a);
  if (periodic) {  // walls take momentum too, so only a periodic box can check this
    std::printf(", |dP - F_fluid|/|F_fluid| = %.2e", step_error);
    EXPECT_LT(step_error, 1e-11);  // dP is a difference of sums over the whole box
  }
  std::printf("\n");
}

TEST(IbmConservation, D2Q9CirclesPeriodicAndNearWalls) {
  LagrangianPoints<2> points;
  add_circle(points, 0, 4.0, 0.7);
  add_circle(points, 1, 3.0, 0.4);
  std::vector<RigidBody<2>> bodies(2);
  bodies[0] = {pfdem::Vec2(10.3, 11.8), pfdem::Vec2(0.02, -0.01), 0.003};
  bodies[1] = {pfdem::Vec2(20.6, 3.4), pfdem::Vec2(-0.01, 0.0), -0.002};  // crosses the face
  check<D2Q9>(Boundaries<2>{}, points, bodies, "periodic");
  Boundaries<2> walls;
  walls.set(0, BoundaryType::wall).set(1, BoundaryType::open);
  bodies[1].centre_lu = pfdem::Vec2(20.2, 3.2);  // its rim 0.3 from the wall at x = 23.5
  check<D2Q9>(walls, points, bodies, "walls and open faces");
}

TEST(IbmConservation, D3Q15SphereAndPibmParticles) {
  LagrangianPoints<3> points;
  add_sphere(points, 0, 4.0, 0.8);
  add_particle(points, 1, 0.5);
  add_particle(points, 2, 1.0);
  std::vector<RigidBody<3>> bodies(3);
  bodies[0] = {pfdem::Vec3(12.0, 11.5, 10.2), pfdem::Vec3(0.01, 0.0, -0.02), pfdem::Vec3(0, 0, 0.01)};
  bodies[1] = {pfdem::Vec3(0.2, 5.5, 22.9), pfdem::Vec3(0.0, 0.0, -0.01), pfdem::Vec3::Zero()};
  bodies[2] = {pfdem::Vec3(6.1, 20.4, 3.3), pfdem::Vec3(0.0, 0.01, -0.01), pfdem::Vec3::Zero()};
  check<D3Q15>(Boundaries<3>{}, points, bodies, "periodic");
  Boundaries<3> box;
  for (int a = 0; a < 3; ++a) box.set(a, BoundaryType::wall);
  check<D3Q15>(box, points, bodies, "closed box");
}

// Near-wall spreading (ibm::spreading_stencils): away from walls both modes are the plain delta;
// at a wall `renormalize` gives the fluid all of a point's force and `absorb` the fraction of its
// δ_h weights that lie inside (the rest belongs to the wall), with each kept node's weight as far
// from the wall.
TEST(WallSpreading, RenormalizeKeepsAllAbsorbKeepsThePlainWeights) {
  Boundaries<2> walls;
  for (int a = 0; a < 2; ++a) walls.set(a, BoundaryType::wall);
  Fluid<D2Q9> fluid(Grid<2>({12, 12}), 0.7, walls);
  for (double y : {6.3, 0.2, -0.4}) {  // bulk, one node in, at the wall (node 0 at 0, wall at −½)
    const pfdem::Vec2 x(5.7, y);
    double kept_renormalized = 0, kept_absorbed = 0;
    const auto r = spreading_stencils(fluid, x, WallSpreading::renormalize, kept_renormalized);
    const auto a = spreading_stencils(fluid, x, WallSpreading::absorb, kept_absorbed);
    double sum_r = 0, sum_a = 0, plain = 0;
    for (int k = 0; k < r[1].size; ++k) sum_r += r[1].weight[k];
    for (int k = 0; k < a[1].size; ++k) {
      sum_a += a[1].weight[k];
      EXPECT_NEAR(a[1].weight[k], cosine_delta(a[1].node[k] - y), 1e-15);  // Eq. 4.11 itself
    }
    for (int i = int(std::floor(y)) - 1; i <= int(std::floor(y)) + 2; ++i)
      if (i >= 0) plain += cosine_delta(i - y);
    std::printf("point at y = %+.1f lu: renormalize keeps %.4f, absorb keeps %.4f\n", y,
                kept_renormalized, kept_absorbed);
    EXPECT_EQ(kept_renormalized, 1.0);
    EXPECT_NEAR(sum_r, 1.0, 1e-15);
    EXPECT_NEAR(kept_absorbed, sum_a, 1e-15);  // the x weights sum to 1 at x = 5.7
    EXPECT_NEAR(kept_absorbed, plain, 1e-15);
    if (y > 2) {
      EXPECT_NEAR(kept_absorbed, 1.0, 1e-15);
    }
    if (y < 0) {
      EXPECT_LT(kept_absorbed, 0.6);
    }
  }
}

}  // namespace
