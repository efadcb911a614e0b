// Three-point Lagrange interpolation (Eq. 4.6 / 5.5) is exact for quadratics between the first
// and last nodes, also with the one-sided stencil next to a wall (no extrapolation beyond the end
// nodes), and so reproduces equilibrium populations of a linear flow.
#include "pfdem/ibm/lagrange_interpolation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "pfdem/lbm/d2q9.hpp"
#include "pfdem/lbm/d3q15.hpp"

namespace {

using namespace pfdem::ibm;
using namespace pfdem::lbm;

TEST(LagrangeInterpolation, ExactForQuadraticsAlsoNextToWalls) {
  auto p = [](double x) { return 0.3 - 1.2 * x + 0.7 * x * x; };
  double worst = 0.0;
  for (double x = -0.5; x <= 11.5; x += 0.05) {
    const AxisStencil<3> s = lagrange_stencil(x, 12, false);
    double v = 0.0;
    for (int k = 0; k < 3; ++k) v += s.weight[k] * p(s.node[k]);
    // Between the first and last nodes: exact (one-sided stencils at the ends). In the half
    // spacing between an end node and the wall: that node's value, no extrapolation.
    const double expected = p(std::clamp(x, 0.0, 11.0));
    worst = std::max(worst, std::abs(v - expected));
  }
  std::printf("Lagrange 3-point: max error on a quadratic = %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

// u linear in x makes f^eq quadratic, which the tensor-product stencil reproduces exactly.
template <class L>
void reproduces_linear_flow_equilibrium() {
  constexpr int dim = L::dim;
  std::array<int, dim> n;
  n.fill(8);
  Boundaries<dim> bc;
  bc.set(0, BoundaryType::wall);
  Fluid<L> fluid(Grid<dim>(n), 0.8, bc);
  auto u_at = [](const pfdem::Vec<dim>& x) {
    pfdem::Vec<dim> u = pfdem::Vec<dim>::Zero();
    u[0] = 0.01 + 0.002 * x[dim - 1];
    u[1] = -0.003 * x[0];
    return u;
  };
  for (std::size_t c = 0; c < fluid.grid().cells(); ++c) {
    pfdem::Vec<dim> x;
    const auto xi = fluid.grid().coordinates(c);
    for (int a = 0; a < dim; ++a) x[a] = xi[a];
    fluid.set_equilibrium(c, 1.0, u_at(x));
  }
  double worst = 0.0;
  for (double s : {0.2, 3.37, 6.9}) {  // 0.2 and 6.9: one-sided next to the x walls
    pfdem::Vec<dim> x = pfdem::Vec<dim>::Constant(3.6);
    x[0] = s;
    const auto f = interpolate_populations(fluid, x);
    std::array<double, dim> u;
    for (int d = 0; d < dim; ++d) u[d] = u_at(x)[d];
    for (int i = 0; i < L::q; ++i) worst = std::max(worst, std::abs(f[i] - equilibrium<L>(i, 1.0, u)));
  }
  std::printf("%s: max error of interpolated equilibrium populations = %.2e\n", L::name, worst);
  EXPECT_LT(worst, 1e-14);
}

TEST(LagrangeInterpolation, D2Q9LinearFlowIsExact) { reproduces_linear_flow_equilibrium<D2Q9>(); }
TEST(LagrangeInterpolation, D3Q15LinearFlowIsExact) { reproduces_linear_flow_equilibrium<D3Q15>(); }

}  // namespace
