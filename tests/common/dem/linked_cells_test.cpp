// Linked cells (§2.3) find exactly the pairs a brute-force search finds, for random polydisperse
// 2D and 3D sets, and across the rebuilds XRES triggers while the particles move.
#include "pfdem/dem/linked_cells.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <set>

#include "pfdem/core/rng.hpp"

namespace pfdem::dem {
namespace {

template <int Dim>
std::set<std::pair<uint32_t, uint32_t>> listed(const NeighborList<Dim>& list) {
  std::set<std::pair<uint32_t, uint32_t>> s;
  for (uint32_t i = 0; i + 1 < list.start.size(); ++i)
    for (uint32_t k = list.start[i]; k < list.start[i + 1]; ++k) s.emplace(i, list.partner[k]);
  return s;
}

template <int Dim>
void check_random_set(size_t n, double box, int threads) {
  Rng rng(42 + Dim);
  std::vector<Vec<Dim>> x(n);
  std::vector<double> r(n);
  const double side = 1e-2;
  for (size_t i = 0; i < n; ++i) {
    for (int d = 0; d < Dim; ++d) x[i][d] = rng.uniform(0, side);
    r[i] = rng.uniform() < 0.2 ? 4e-4 : rng.uniform(0.5e-4, 1.5e-4);  // 8:1 polydisperse
  }
  const double tol = 2e-5, xres = 2e-5;
  LinkedCells<Dim> cells(Vec<Dim>::Zero(), Vec<Dim>::Constant(side), box);
  NeighborList<Dim> list;
  ThreadPool pool(threads);
  std::vector<Vec<Dim>> reference = x;
  int rebuilds = 0;
  size_t touching_checked = 0;
  for (int step = 0; step < 60; ++step) {
    double max_move = 0;
    for (size_t i = 0; i < n; ++i) max_move = std::max(max_move, (x[i] - reference[i]).norm());
    if (step == 0 || max_move > xres) {
      cells.rebuild(x, r, tol, list, pool);
      reference = x;
      ++rebuilds;
      const auto expected = brute_force_pairs<Dim>(x, r, tol);
      const auto found = listed(list);
      ASSERT_EQ(found.size(), expected.size()) << "rebuild " << rebuilds;
      for (const auto& p : expected) ASSERT_TRUE(found.contains(p));
    }
    // Between rebuilds every touching pair must be listed.
    const auto found = listed(list);
    for (const auto& p : brute_force_pairs<Dim>(x, r, 0.0)) {
      ASSERT_TRUE(found.contains(p)) << "touching pair missing at step " << step;
      ++touching_checked;
    }
    for (size_t i = 0; i < n; ++i)
      for (int d = 0; d < Dim; ++d) x[i][d] += rng.uniform(-0.4, 0.4) * xres;
  }
  std::printf("%dD, %zu particles, box %.1e m, %d threads: %d rebuilds, %zu pairs listed, %zu "
              "touching-pair checks\n", Dim, n, box, threads, rebuilds, list.pairs(), touching_checked);
  EXPECT_GT(rebuilds, 2);
}

TEST(LinkedCells, MatchesBruteForce2D) {
  check_random_set<2>(1500, 9e-4, 1);
  check_random_set<2>(1500, 3e-4, 2);  // boxes smaller than the largest particle
}
TEST(LinkedCells, MatchesBruteForce3D) {
  check_random_set<3>(1500, 9e-4, 1);
  check_random_set<3>(1500, 4.3e-4, 2);
}

// A shuffled 4 × 4 × 3 grid of cell centres comes back row by row: the cell (x, y, z) at rank
// x + 4 y + 16 z; every particle exactly once.
TEST(LinkedCells, SpatialOrderGoesRowByRow) {
  std::vector<Vec3> x;
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 4; ++y)
      for (int c = 0; c < 4; ++c) x.push_back(Vec3(c + 0.5, y + 0.5, z + 0.5));
  Rng rng(3);
  for (size_t i = x.size() - 1; i > 0; --i) std::swap(x[i], x[size_t(rng.uniform() * double(i + 1)) % (i + 1)]);
  const std::vector<uint32_t> order = spatial_order<3>(x, Vec3::Zero(), 1.0);
  ASSERT_EQ(order.size(), x.size());
  std::set<uint32_t> seen(order.begin(), order.end());
  EXPECT_EQ(seen.size(), x.size());
  for (size_t rank = 0; rank < order.size(); ++rank) {
    const Vec3& p = x[order[rank]];
    EXPECT_EQ(size_t(p.x()) + 4 * size_t(p.y()) + 16 * size_t(p.z()), rank)
        << "cell (" << p.transpose() << ")";
  }
}

}  // namespace
}  // namespace pfdem::dem
