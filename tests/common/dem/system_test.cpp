// Whole-system checks: an elastic frictionless box conserves energy; a run stopped at step k and
// restarted from its checkpoint is bit-identical to the uninterrupted run; results do not depend
// on the thread count; storing the particles in spatial order changes only round-off; bad
// set-ups are rejected.
#include "pfdem/dem/system.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "dem_test_util.hpp"
#include "pfdem/core/errors.hpp"
#include "pfdem/core/rng.hpp"
#include "pfdem/dem/generation.hpp"

namespace pfdem::dem {
namespace {

template <int Dim>
DemSystem<Dim> gas_in_box(size_t n, double friction, uint64_t seed) {
  const double side = 6e-3, r = 1e-4;
  Material m = testing::glass_like(8.7e9, 0.3, friction);
  auto s = testing::empty_system<Dim>(Vec<Dim>::Zero(), Vec<Dim>::Constant(side), 0, 1e-5);
  s.materials = {m};
  s.walls = make_box<Dim>("box", Vec<Dim>::Zero(), Vec<Dim>::Constant(side), 0);
  Rng rng(seed);
  const auto placed = generate_random<Dim>({{r, n, 1500, 0, 0}}, Vec<Dim>::Zero(),
                                           Vec<Dim>::Constant(side), 1e-6, rng, "particles");
  for (const auto& p : placed) {
    Vec<Dim> v;
    for (int d = 0; d < Dim; ++d) v[d] = rng.uniform(-1, 1);
    s.particles.add(p.position, r, 1500, 0, 0, v);
  }
  s.settings.time_step_s = 0.1 * s.rayleigh_time_step();
  return s;
}

template <int Dim>
void check_energy(size_t n) {
  auto s = gas_in_box<Dim>(n, 0.0, 7);
  ThreadPool pool(1);
  s.initialize(pool);
  const double e0 = s.energy().total();
  double worst = 0;
  for (int k = 0; k < 40; ++k) {
    s.advance(500, pool);
    worst = std::max(worst, std::abs(s.energy().total() - e0) / e0);
  }
  std::printf("%dD elastic frictionless box, %zu particles, %lld steps, %lld rebuilds: max |ΔE|/E = "
              "%.2e\n", Dim, n, s.step, s.counters().rebuilds, worst);
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(s.counters().rebuilds, 1);
}

TEST(DemSystem, ElasticFrictionlessBoxConservesEnergy2D) { check_energy<2>(300); }
TEST(DemSystem, ElasticFrictionlessBoxConservesEnergy3D) { check_energy<3>(300); }

template <int Dim>
std::vector<unsigned char> state_bytes(const DemSystem<Dim>& s) {
  std::vector<unsigned char> bytes;
  auto append = [&](const auto& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(v.data());
    bytes.insert(bytes.end(), p, p + v.size() * sizeof(v[0]));
  };
  append(s.particles.position);
  append(s.particles.velocity);
  append(s.particles.angular_velocity);
  return bytes;
}

void check_restart(bool sort_at_rebuild) {
  auto straight = gas_in_box<3>(200, 0.3, 11);
  straight.settings.gravity = Vec3(0, 0, -9.8);
  straight.settings.sort_at_rebuild = sort_at_rebuild;
  auto interrupted = straight;
  ThreadPool pool(1);
  straight.initialize(pool);
  straight.advance(3000, pool);

  interrupted.initialize(pool);
  interrupted.advance(1234, pool);
  const auto file = std::filesystem::temp_directory_path() / "pfdem_system_restart.chk";
  CheckpointWriter out;
  interrupted.save(out);
  out.commit(file);
  auto restarted = gas_in_box<3>(200, 0.3, 11);  // same set-up, state from the file
  restarted.settings.gravity = Vec3(0, 0, -9.8);
  restarted.settings.sort_at_rebuild = sort_at_rebuild;
  CheckpointReader in(file);
  restarted.load(in);
  restarted.initialize(pool);
  restarted.advance(3000 - 1234, pool);
  EXPECT_EQ(restarted.step, straight.step);
  EXPECT_TRUE(state_bytes(restarted) == state_bytes(straight));
  EXPECT_EQ(restarted.particles.id, straight.particles.id);
  std::filesystem::remove(file);
}

TEST(DemSystem, RestartIsBitIdentical) {
  check_restart(false);
  check_restart(true);
}

template <int Dim>
void check_thread_counts(size_t n, bool sort_at_rebuild) {
  auto one = gas_in_box<Dim>(n, 0.3, 5);
  one.settings.sort_at_rebuild = sort_at_rebuild;
  Vec<Dim> g = Vec<Dim>::Zero();
  g[Dim - 1] = -9.8;
  one.settings.gravity = g;
  ThreadPool p1(1);
  auto other = one;
  one.initialize(p1);
  one.advance(2000, p1);
  for (int threads : {2, 3, 5}) {
    auto many = other;
    ThreadPool pool(threads);
    many.initialize(pool);
    many.advance(2000, pool);
    EXPECT_TRUE(state_bytes(one) == state_bytes(many)) << threads << " threads";
  }
}

TEST(DemSystem, ThreadCountDoesNotChangeResults) {
  check_thread_counts<2>(400, false);
  check_thread_counts<3>(300, false);
  check_thread_counts<3>(300, true);
  check_thread_counts<2>(1, false);  // fewer particles than threads
}

// Storing the particles in spatial order at the rebuilds renumbers every list and mirrors the
// histories of the pairs whose bodies swap; the motion must stay the same up to the round-off of
// summing a particle's forces in another order. A square (2D) / simple cubic (3D) lattice of
// pressed frictional particles, created in random order and shaken: every contact lasts across
// the rebuilds, so a lost or unmirrored tangential history would show at the 1e-3 level.
template <int Dim>
void check_sorting(int per_side) {
  const double r = 1e-4, spacing = 0.998 * 2 * r, side = (per_side + 1) * spacing;
  // XRES of 1e-8 m: the vibrating lattice triggers rebuilds.
  auto creation_order = testing::empty_system<Dim>(Vec<Dim>::Zero(), Vec<Dim>::Constant(side), 0, 1e-8);
  creation_order.materials = {testing::glass_like(8.7e9, 0.3, 0.3)};
  // Walls at the lattice's outer surfaces, pressed as hard as the particles are on each other.
  creation_order.walls = make_box<Dim>("box", Vec<Dim>::Constant(spacing - 0.998 * r),
                                       Vec<Dim>::Constant(per_side * spacing + 0.998 * r), 0);
  std::vector<Vec<Dim>> sites;
  for (int k = 0; k < (Dim == 3 ? per_side : 1); ++k)
    for (int j = 0; j < per_side; ++j)
      for (int i = 0; i < per_side; ++i) {
        Vec<Dim> x;
        x[0] = spacing * (i + 1);
        x[1] = spacing * (j + 1);
        if constexpr (Dim == 3) x[2] = spacing * (k + 1);
        sites.push_back(x);
      }
  Rng rng(21);
  for (size_t i = sites.size() - 1; i > 0; --i) std::swap(sites[i], sites[size_t(rng.uniform() * double(i + 1)) % (i + 1)]);
  for (const auto& x : sites) {
    Vec<Dim> v;
    for (int d = 0; d < Dim; ++d) v[d] = rng.uniform(-0.01, 0.01);
    creation_order.particles.add(x, r, 1500, 0, int32_t(creation_order.particles.size() % 7), v);
  }
  Vec<Dim> g = Vec<Dim>::Zero();
  g[Dim - 1] = -9.8;
  creation_order.settings.gravity = g;
  creation_order.settings.reject_initial_overlap = false;  // pressed lattice
  creation_order.settings.time_step_s = 0.1 * creation_order.rayleigh_time_step();
  ThreadPool pool(2);
  creation_order.initialize(pool);
  creation_order.advance(1000, pool);  // contacts with tangential histories
  auto sorted = creation_order;
  sorted.settings.sort_at_rebuild = true;  // from its next rebuild on
  const long long rebuilds_before = sorted.counters().rebuilds;
  creation_order.advance(3000, pool);
  sorted.advance(3000, pool);
  const size_t n = sites.size();
  ASSERT_GT(sorted.counters().rebuilds, rebuilds_before + 2) << "too few rebuilds to test the renumbering";
  ASSERT_GT(sorted.counters().contacts, n);
  EXPECT_EQ(sorted.counters().contacts, creation_order.counters().contacts);
  size_t moved = 0;
  double worst = 0;
  for (size_t i = 0; i < n; ++i) {
    const uint32_t id = sorted.particles.id[i];
    moved += id != i;
    worst = std::max(worst, (sorted.particles.position[i] - creation_order.particles.position[id]).norm() /
                                creation_order.particles.position[id].norm());
    EXPECT_EQ(sorted.particles.type[i], creation_order.particles.type[id]);
  }
  std::printf("%dD lattice, %zu particles, %zu contacts, %lld rebuilds: %zu stored elsewhere after "
              "sorting, largest relative position difference %.2e\n", Dim, n,
              sorted.counters().contacts, sorted.counters().rebuilds, moved, worst);
  EXPECT_GT(moved, n / 2);
  EXPECT_LT(worst, 1e-10);
}

TEST(DemSystem, SpatialSortingChangesOnlyRoundOff) {
  check_sorting<2>(20);
  check_sorting<3>(7);
}

TEST(DemSystem, RejectsBadSetUps) {
  ThreadPool pool(1);
  auto s = gas_in_box<2>(10, 0.3, 3);
  auto too_large_step = s;
  too_large_step.settings.time_step_s = 2 * s.rayleigh_time_step();
  EXPECT_THROW(too_large_step.initialize(pool), InputError);
  auto bad_xres = s;
  bad_xres.settings.rebuild_distance_m = 2 * s.settings.tolerance_m;
  EXPECT_THROW(bad_xres.initialize(pool), InputError);
  auto overlapping = s;
  overlapping.particles.add(overlapping.particles.position[0], 1e-4, 1500, 0, 0);
  EXPECT_THROW(overlapping.initialize(pool), InputError);
  auto outside = s;
  outside.particles.add(Vec2(1.0, 1.0), 1e-4, 1500, 0, 0);
  EXPECT_THROW(outside.initialize(pool), InputError);
}

}  // namespace
}  // namespace pfdem::dem
