// CPU vs GPU agreement of the ch2 simulators (DESIGN §6 ch2, §7 label `gpu`): from the same
// dense, frictional state with contact histories, 100 steps on `cpu` and on `gpu` agree to 1e-10
// relative in positions with equal contact counts (and, over 45 steps, so do a disc's whose list is
// longer than one 64-bit word of the GPU's touching mask); an elastic frictionless box conserves energy
// on the GPU as on the CPU; a GPU run continued from downloaded histories is bit-identical to an
// uninterrupted one. Every test skips with the reason where no GPU is present.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pfdem/core/log.hpp"
#include "pfdem/dem/generation.hpp"
#include "pfdem/dem/system.hpp"
#include "src/energy_check.hpp"
#include "src/gpu/gpu_dem.hpp"

namespace {

using namespace pfdem;

#define SKIP_WITHOUT_GPU()                                                  \
  do {                                                                      \
    const std::string why = ch2::gpu_unavailable_reason();                  \
    if (!why.empty()) GTEST_SKIP() << "no GPU simulator here: " << why;     \
  } while (0)

dem::Material grain(double yield_pressure_pa = 1.9306e7) {
  dem::Material m;
  m.name = "grain";
  m.young_pa = 8.7e7;  // the quick cases' softened E (Table 2.2 / 100)
  m.poisson = 0.3;
  m.friction = 0.3;
  m.yield_pressure_pa = yield_pressure_pa;
  return m;
}

// A bed of two sizes compacted onto the floor of a box for `settle` steps by a strong body force
// (`compaction` m/s², damped at 500 1/s, so it packs within a few ms), then left under gravity
// alone: many sliding, sticking and (Thornton–Ning) plastic contacts, all with history.
template <int Dim>
dem::DemSystem<Dim> compacted_bed(const dem::AnyContactModel& model, size_t count, long long settle,
                                  double yield_pressure_pa = 1.9306e7, double compaction = 500) {
  dem::DemSystem<Dim> s;
  s.materials = {grain(yield_pressure_pa)};
  s.model = model;
  const double r = 1.3e-4;
  const Vec<Dim> lo = Vec<Dim>::Zero();
  Vec<Dim> hi = Vec<Dim>::Constant(40 * r);
  if constexpr (Dim == 3) hi[2] = 12 * r;
  s.settings.domain_lo = lo;
  s.settings.domain_hi = hi;
  s.settings.gravity = Vec<Dim>::Zero();
  s.settings.gravity[1] = -compaction;
  s.settings.tolerance_m = 0.05 * r;
  s.settings.rebuild_distance_m = 0.05 * r;
  s.settings.damping_rate_1_s = 500;
  s.walls = dem::make_box<Dim>("box", lo, hi, 0);
  Rng rng(7);
  const std::vector<dem::ParticleSpecies> species = {{r, count / 4, 400, 0, 0},
                                                     {0.6 * r, count - count / 4, 7800, 0, 1}};
  for (const auto& p : dem::generate_random<Dim>(species, lo, hi, 0.02 * r, rng, "bed")) {
    Vec<Dim> v = Vec<Dim>::Zero();
    s.particles.add(p.position, p.species->radius_m, p.species->density_kg_m3, 0, p.species->type, v);
  }
  s.settings.time_step_s = 0.2 * s.rayleigh_time_step();
  ThreadPool pool(2);
  s.initialize(pool);
  s.advance(settle, pool);
  s.settings.damping_rate_1_s = 0;  // the compared steps are undamped, under gravity
  s.settings.gravity[1] = -9.8;
  return s;
}

template <int Dim>
double relative_position_difference(const dem::DemSystem<Dim>& a, const dem::DemSystem<Dim>& b) {
  double worst = 0;
  for (size_t i = 0; i < a.particles.size(); ++i)
    worst = std::max(worst, (a.particles.position[i] - b.particles.position[i]).norm() /
                                b.particles.position[i].norm());
  return worst;
}

// Where two runs part: steps one at a time on both, reporting the first step whose forces differ
// and the particle with the largest difference, so a failure says which law or event to look at.
template <int Dim>
void report_first_divergence(const dem::DemSystem<Dim>& start, long long steps) {
  dem::DemSystem<Dim> cpu = start;
  ThreadPool pool(1);
  cpu.initialize(pool);
  dem::DemSystem<Dim> gpu_state = start;
  ch2::GpuDem<Dim> gpu(gpu_state);
  for (long long k = 1; k <= steps; ++k) {
    cpu.advance(1, pool);
    gpu.advance(1);
    gpu.download_particles(gpu_state);
    double worst = 0;
    size_t at = 0;
    for (size_t i = 0; i < cpu.particles.size(); ++i) {
      const double d = (gpu_state.particles.force[i] - cpu.particles.force[i]).norm() /
                       std::max(cpu.particles.force[i].norm(), 1e-300);
      if (d > worst) {
        worst = d;
        at = i;
      }
    }
    if (worst == 0) continue;
    log::info("first difference at step {}: particle {} (radius {} m) force relative difference {}, "
              "cpu force {} {} gpu force {} {}; position difference {}",
              k, at, cpu.particles.radius[at], worst, cpu.particles.force[at][0],
              cpu.particles.force[at][1], gpu_state.particles.force[at][0],
              gpu_state.particles.force[at][1], relative_position_difference(gpu_state, cpu));
    return;
  }
  log::info("no difference in forces over {} single steps", steps);
}

// Listed pairs whose largest overlap so far passed the Thornton–Ning yield overlap δ_y.
template <int Dim>
size_t plastic_contacts(const dem::DemSystem<Dim>& s) {
  const auto& list = s.neighbors();
  const auto& P = s.particles;
  size_t plastic = 0;
  for (size_t i = 0; i < P.size(); ++i)
    for (uint32_t k = list.start[i]; k < list.start[i + 1]; ++k) {
      const uint32_t j = list.partner[k];
      const dem::ContactPair c{s.pair_materials()[0], dem::effective(P.radius[i], P.radius[j]),
                               dem::effective(P.mass[i], P.mass[j])};
      if (list.history[k].max_overlap > dem::ThorntonNingNormal::yield_overlap(c)) ++plastic;
    }
  return plastic;
}

// A yield pressure low enough that the compacted bed holds plastic (Thornton–Ning) contacts.
constexpr double kSoftYieldPa = 2e6;

// The soft 2D bed pressed at 500 m/s² reaches overlaps of 0.09–0.10 R, at the blow-up guard's
// 0.1 R (on the H200 host's compiler one contact passed it, 2026-12-20): it is pressed at
// 300 m/s² (0.06 R, still three quarters of its contacts plastic).
template <int Dim>
void expect_agreement(const dem::AnyContactModel& model, size_t count) {
  const bool plastic_law = std::holds_alternative<dem::ThorntonNingMindlin>(model);
  const dem::DemSystem<Dim> start =
      compacted_bed<Dim>(model, count, 30000, plastic_law ? kSoftYieldPa : 1.9306e7,
                         plastic_law && Dim == 2 ? 300 : 500);
  ASSERT_GT(start.counters().contacts, count / 2) << "the bed should be dense";
  if (plastic_law) {
    const size_t plastic = plastic_contacts(start);
    log::info("{} of {} contacts have yielded", plastic, start.counters().contacts);
    ASSERT_GT(plastic, start.counters().contacts / 10) << "the bed should hold plastic contacts";
  }

  dem::DemSystem<Dim> cpu = start;
  ThreadPool pool(1);
  cpu.initialize(pool);
  cpu.advance(100, pool);

  dem::DemSystem<Dim> gpu_state = start;
  ch2::GpuDem<Dim> gpu(gpu_state);
  gpu.advance(100);
  gpu.download_particles(gpu_state);
  const dem::DemCounters gc = gpu.counters();

  const double worst = relative_position_difference(gpu_state, cpu);
  log::info("{}D, {} particles, {} contacts: max relative position difference after 100 steps {}",
            Dim, count, cpu.counters().contacts, worst);
  EXPECT_LT(worst, 1e-10);
  if (worst >= 1e-10) report_first_divergence<Dim>(start, 100);
  EXPECT_EQ(gc.contacts, cpu.counters().contacts);
  EXPECT_EQ(gc.wall_contacts, cpu.counters().wall_contacts);
  EXPECT_EQ(gpu_state.step, cpu.step);
  EXPECT_DOUBLE_EQ(gpu_state.time_s, cpu.time_s);
}

// Each contact law in each dimension.
TEST(GpuAgreement, HertzMindlin2D) {
  SKIP_WITHOUT_GPU();
  expect_agreement<2>(dem::HertzMindlin{}, 400);
}

TEST(GpuAgreement, ThorntonNingMindlin2D) {
  SKIP_WITHOUT_GPU();
  expect_agreement<2>(dem::ThorntonNingMindlin{}, 400);
}

TEST(GpuAgreement, HertzMindlin3D) {
  SKIP_WITHOUT_GPU();
  expect_agreement<3>(dem::HertzMindlin{}, 800);
}

TEST(GpuAgreement, ThorntonNingMindlin3D) {
  SKIP_WITHOUT_GPU();
  expect_agreement<3>(dem::ThorntonNingMindlin{}, 800);
}

// One large disc ringed by small ones a hair apart (listed, not yet touching) moving onto it, each
// with a tangential velocity too: the large disc's list holds 80 entries, more than the 64 of one
// word of its touching mask on the GPU (touching_mask.hpp), so once they touch its results are
// gathered from two mask words.
dem::DemSystem<2> ringed_disc(size_t ring) {
  dem::DemSystem<2> s;
  s.materials = {grain()};
  s.model = dem::HertzMindlin{};
  const double r = 1.3e-4, big = 25 * r;
  const Vec<2> lo = Vec<2>::Zero(), hi = Vec<2>::Constant(80 * r), centre = Vec<2>::Constant(40 * r);
  s.settings.domain_lo = lo;
  s.settings.domain_hi = hi;
  s.settings.gravity = Vec<2>::Zero();
  s.settings.tolerance_m = 0.05 * r;
  s.settings.rebuild_distance_m = 0.05 * r;
  s.walls = dem::make_box<2>("box", lo, hi, 0);
  s.particles.add(centre, big, 2500, 0, 0, Vec<2>::Zero());
  Rng rng(11);
  for (size_t k = 0; k < ring; ++k) {
    const double angle = 2 * std::numbers::pi * double(k) / double(ring);
    const Vec<2> out{std::cos(angle), std::sin(angle)};
    const Vec<2> along{-out[1], out[0]};
    const Vec<2> v = -0.05 * out + rng.uniform(-0.05, 0.05) * along;  // m/s
    s.particles.add(centre + (big + r + 0.005 * r) * out, r, 2500, 0, 1, v);
  }
  s.settings.time_step_s = 0.2 * s.rayleigh_time_step();
  ThreadPool pool(1);
  s.initialize(pool);
  return s;
}

TEST(GpuAgreement, ListLongerThanOneMaskWord2D) {
  SKIP_WITHOUT_GPU();
  const dem::DemSystem<2> start = ringed_disc(80);
  const auto& list = start.neighbors();
  ASSERT_EQ(list.start[1] - list.start[0], 80u) << "the large disc should list every ring disc";
  dem::DemSystem<2> cpu = start;
  ThreadPool pool(1);
  cpu.initialize(pool);
  cpu.advance(45, pool);  // the ring touches from about step 15 and has rebounded by step 60
  ASSERT_GT(cpu.counters().contacts, 64u) << "the ring should touch the large disc by now";
  dem::DemSystem<2> gpu_state = start;
  ch2::GpuDem<2> gpu(gpu_state);
  gpu.advance(45);
  gpu.download_particles(gpu_state);
  const double worst = relative_position_difference(gpu_state, cpu);
  log::info("2D, a disc with an 80-entry list, {} contacts: max relative position difference after "
            "45 steps {}", cpu.counters().contacts, worst);
  EXPECT_LT(worst, 1e-10);
  EXPECT_EQ(gpu.counters().contacts, cpu.counters().contacts);
}

template <int Dim>
void expect_energy_conserved(size_t count) {
  const dem::Material m = grain();
  const ch2::EnergyCheck cpu = ch2::elastic_box_energy<Dim>(m, 1.3e-4, 2500, count, 20000, false);
  const ch2::EnergyCheck gpu = ch2::elastic_box_energy<Dim>(m, 1.3e-4, 2500, count, 20000, true);
  log::info("{}D elastic frictionless box, {} particles, 20000 steps: relative energy drift cpu {}, gpu {}",
            Dim, count, cpu.max_relative_drift, gpu.max_relative_drift);
  EXPECT_LT(gpu.max_relative_drift, 1e-3);
  // Same scheme, same law: the drift is the integrator's, so it matches the CPU's in size.
  EXPECT_LT(gpu.max_relative_drift, 2 * cpu.max_relative_drift + 1e-9);
}

TEST(GpuEnergy, ElasticFrictionlessBox2D) {
  SKIP_WITHOUT_GPU();
  expect_energy_conserved<2>(300);
}

TEST(GpuEnergy, ElasticFrictionlessBox3D) {
  SKIP_WITHOUT_GPU();
  expect_energy_conserved<3>(1000);
}

// download_contacts + a new GpuDem from that state continues bit for bit (the checkpoint path).
TEST(GpuRestart, ContinuesBitForBit) {
  SKIP_WITHOUT_GPU();
  const dem::DemSystem<2> start = compacted_bed<2>(dem::HertzMindlin{}, 400, 30000);
  dem::DemSystem<2> straight = start;
  {
    ch2::GpuDem<2> gpu(straight);
    gpu.advance(300);
    gpu.download_particles(straight);
  }
  dem::DemSystem<2> split = start;
  {
    ch2::GpuDem<2> gpu(split);
    gpu.advance(150);
    gpu.download_contacts(split);
  }
  ThreadPool pool(1);
  split.initialize(pool);
  {
    ch2::GpuDem<2> gpu(split);
    gpu.advance(150);
    gpu.download_particles(split);
  }
  for (size_t i = 0; i < start.particles.size(); ++i) {
    ASSERT_EQ(split.particles.position[i], straight.particles.position[i]) << "particle " << i;
    ASSERT_EQ(split.particles.velocity[i], straight.particles.velocity[i]) << "particle " << i;
  }
}

}  // namespace
