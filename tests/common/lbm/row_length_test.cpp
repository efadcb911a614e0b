// The step collides and streams a row in packs whose width and alignment depend on the row length
// n0 (fluid.cpp: aligned packs of 8 where 8 divides n0, unaligned packs with an overlapping last
// one for other n0 ≥ 8, packs of 2 or single nodes for short rows), and it handles the faces
// along x inside the pack loop but the faces along y and z by a per-row plan. Two symmetries of
// the lattice Boltzmann equation check every one of those paths against another:
//  - transposing the box (x ↔ y) transposes the flow: the x faces of a row length n0 against the
//    y faces of the transposed box (rows of 7 nodes: single-node packs);
//  - a flow periodic along x with period p, in a periodic box of k·p nodes, stays k copies of the
//    flow in a box of p nodes.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "pfdem/lbm/d2q9.hpp"
#include "pfdem/lbm/d3q15.hpp"
#include "pfdem/lbm/fluid.hpp"

namespace {

using namespace pfdem::lbm;

// An uneven initial state and force field: node (x, y, z) of a box of n nodes.
template <int Dim>
double density_at(const std::array<int, Dim>& x) {
  return 1.0 + 0.01 * std::sin(0.7 * x[0] + 1.3 * x[1] + (Dim == 3 ? 0.4 * x[Dim - 1] : 0.0));
}
template <int Dim>
pfdem::Vec<Dim> velocity_at(const std::array<int, Dim>& x) {
  pfdem::Vec<Dim> u = pfdem::Vec<Dim>::Zero();
  u[0] = 0.02 * std::cos(0.9 * x[0] + 0.5 * x[1]);
  u[1] = 0.015 * std::sin(0.3 * x[0] - 1.1 * x[1]);
  if constexpr (Dim == 3) u[2] = 0.01 * std::cos(0.8 * x[2] + 0.2 * x[0]);
  return u;
}
template <int Dim>
pfdem::Vec<Dim> force_at(const std::array<int, Dim>& x) {
  pfdem::Vec<Dim> f = pfdem::Vec<Dim>::Zero();
  f[0] = 2e-5 * std::sin(1.7 * x[1] + 0.3 * x[0]);
  f[1] = -1e-5 * std::cos(0.6 * x[0]);
  return f;
}

// x ↔ y of a vector, a direction, a node and a set of faces.
template <int Dim>
pfdem::Vec<Dim> swapped(pfdem::Vec<Dim> v) {
  std::swap(v[0], v[1]);
  return v;
}
template <int Dim>
std::array<int, Dim> swapped(std::array<int, Dim> x) {
  std::swap(x[0], x[1]);
  return x;
}
template <class L>
int swapped_direction(int i) {
  for (int j = 0; j < L::q; ++j)
    if (swapped<L::dim>(L::c[j]) == L::c[i]) return j;
  return -1;
}
template <int Dim>
Boundaries<Dim> swapped(const Boundaries<Dim>& b) {
  Boundaries<Dim> t = b;
  for (int side = 0; side < 2; ++side) {
    t.face(0, side) = b.face(1, side);
    t.face(1, side) = b.face(0, side);
  }
  for (auto& face : t.faces) std::swap(face.wall_velocity_lu[0], face.wall_velocity_lu[1]);
  return t;
}

// 30 steps of the flow above in a box of n nodes with faces b, a force field if forced.
template <class L>
Fluid<L> evolve(const std::array<int, L::dim>& n, const Boundaries<L::dim>& b, bool forced,
                bool transposed) {
  const Grid<L::dim> grid(transposed ? swapped<L::dim>(n) : n);
  Fluid<L> fluid(grid, 0.7, b, 1);
  const auto original = [&](std::size_t c) {  // node of the untransposed box
    const std::array<int, L::dim> x = grid.coordinates(c);
    return transposed ? swapped<L::dim>(x) : x;
  };
  for (std::size_t c = 0; c < grid.cells(); ++c) {
    const pfdem::Vec<L::dim> u = velocity_at<L::dim>(original(c));
    fluid.set_equilibrium(c, density_at<L::dim>(original(c)), transposed ? swapped<L::dim>(u) : u);
  }
  for (int s = 0; s < 30; ++s) {
    if (forced) {
      fluid.clear_force_field();
      for (std::size_t c = 0; c < grid.cells(); ++c) {
        const pfdem::Vec<L::dim> f = force_at<L::dim>(original(c)) * std::cos(0.2 * s);
        fluid.add_force(c, transposed ? swapped<L::dim>(f) : f);
      }
    }
    fluid.step();
  }
  return fluid;
}

// Largest difference between the box of n nodes and the transposed box, population by population.
template <class L>
double transposition_error(const std::array<int, L::dim>& n, const Boundaries<L::dim>& b,
                           bool forced) {
  const Fluid<L> box = evolve<L>(n, b, forced, false);
  const Fluid<L> transposed = evolve<L>(n, swapped(b), forced, true);
  const Grid<L::dim>& grid = box.grid();
  double error = 0.0;
  for (std::size_t c = 0; c < grid.cells(); ++c) {
    const std::size_t t = transposed.grid().index(swapped<L::dim>(grid.coordinates(c)));
    for (int i = 0; i < L::q; ++i)
      error = std::max(error, std::abs(box.population(i, c) -
                                       transposed.population(swapped_direction<L>(i), t)));
  }
  return error;
}

// Face sets along x whose corners are symmetric under x ↔ y (a link crossing two walls takes
// the wall velocity of the higher axis, so a moving wall meets only periodic faces).
template <int Dim>
std::vector<Boundaries<Dim>> x_face_sets() {
  std::vector<Boundaries<Dim>> sets(4);
  sets[0].set(0, BoundaryType::wall);  // x walls, y periodic
  std::array<double, Dim> up{}, down{};
  up[1] = 0.03;
  down[1] = -0.02;
  sets[1].set(0, 0, BoundaryType::wall, down).set(0, 1, BoundaryType::wall, up);  // moving x walls
  sets[2].set(0, BoundaryType::wall).set(1, BoundaryType::open);                 // walls + open
  sets[3].set(0, 0, BoundaryType::open).set(0, 1, BoundaryType::wall).set(1, BoundaryType::wall);
  if constexpr (Dim == 3)
    for (std::size_t k = 2; k < sets.size(); ++k) sets[k].set(2, BoundaryType::wall);
  return sets;
}

// Row lengths for every pack path: single nodes (5), packs of 2 (6), unaligned packs of 8 with an
// overlapping last one (12, 15), aligned packs of 8 (16).
constexpr std::array<int, 5> kRowLengths{5, 6, 12, 15, 16};

TEST(RowLength, TransposingTheBoxTransposesTheFlowD2Q9) {
  for (const Boundaries<2>& b : x_face_sets<2>())
    for (int n0 : kRowLengths)
      for (bool forced : {false, true})
        EXPECT_LT(transposition_error<D2Q9>({n0, 7}, b, forced), 1e-15)
            << "n0 = " << n0 << (forced ? ", force field" : "");
}

TEST(RowLength, TransposingTheBoxTransposesTheFlowD3Q15) {
  for (const Boundaries<3>& b : x_face_sets<3>())
    for (int n0 : kRowLengths)
      EXPECT_LT(transposition_error<D3Q15>({n0, 7, 4}, b, true), 1e-15) << "n0 = " << n0;
}

// A periodic box of k·p nodes along x holding k copies of a flow of period p.
template <class L>
double replication_error(int p, int k) {
  std::array<int, L::dim> n_small, n_large;
  n_small.fill(5);
  n_large.fill(5);
  n_small[0] = p;
  n_large[0] = k * p;
  const Fluid<L> small = evolve<L>(n_small, Boundaries<L::dim>{}, true, false);
  // The same functions of x evaluated on the large box would not repeat with period p: fill it
  // from the small box's initial state instead, copy by copy.
  const Grid<L::dim> large_grid(n_large), small_grid(n_small);
  Fluid<L> large(large_grid, 0.7, Boundaries<L::dim>{}, 2);
  const auto small_node = [&](std::size_t c) {
    std::array<int, L::dim> x = large_grid.coordinates(c);
    x[0] %= p;
    return x;
  };
  for (std::size_t c = 0; c < large_grid.cells(); ++c)
    large.set_equilibrium(c, density_at<L::dim>(small_node(c)), velocity_at<L::dim>(small_node(c)));
  for (int s = 0; s < 30; ++s) {
    large.clear_force_field();
    for (std::size_t c = 0; c < large_grid.cells(); ++c)
      large.add_force(c, force_at<L::dim>(small_node(c)) * std::cos(0.2 * s));
    large.step();
  }
  double error = 0.0;
  for (std::size_t c = 0; c < large_grid.cells(); ++c)
    for (int i = 0; i < L::q; ++i)
      error = std::max(error, std::abs(large.population(i, c) -
                                       small.population(i, small_grid.index(small_node(c)))));
  return error;
}

TEST(RowLength, PeriodicCopiesStayCopies) {
  // p = 3: single nodes; 6, 9, 15: packs of 2, unaligned packs of 8; 24: aligned packs of 8.
  for (int k : {2, 3, 5, 8}) {
    EXPECT_LT(replication_error<D2Q9>(3, k), 1e-15) << "D2Q9, " << k << " copies of 3 nodes";
    EXPECT_LT(replication_error<D3Q15>(3, k), 1e-15) << "D3Q15, " << k << " copies of 3 nodes";
  }
}

}  // namespace
