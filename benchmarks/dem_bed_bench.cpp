// Dense granular bed benchmark, the workload of the LIGGGHTS comparison (issue 2, docs/benchmarks.md):
// equal spheres of the die3d material (d = 90 µm, ρ 1500, E 8.7 GPa, ν 0.3, μ 0.3) on an fcc
// lattice (2D: hexagonal) at 0.999 d nearest-neighbour spacing in a walled box under gravity,
// Hertz normal + Mindlin–Deresiewicz (Thornton–Yin) tangential, Δt = 5e-9 s.
//   dem_bed_bench DIM NX NY NZ WARMUP_STEPS STEPS [THREADS] [shuffled] [sorted]
// ("shuffled": the particles created in a random order, as a random generation leaves them, so a
// particle's partners lie anywhere in memory instead of next to it; "sorted": the system stores
// them in spatial order at each rebuild, DemSettings::sort_at_rebuild)
// prints particles, neighbour pairs per particle, contacts per particle and particle-steps/s,
// per wall-clock second and per CPU second of the process (the steadier number on a shared
// machine, where other jobs take the core away; with threads it sums their CPU time).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <ctime>
#include <random>
#include <string>

#include "pfdem/core/timer.hpp"
#include "pfdem/dem/system.hpp"

using namespace pfdem;

namespace {

constexpr double kDiameter = 90e-6, kDensity = 1500, kSpacing = 0.999 * kDiameter;

template <int Dim>
int run(int nx, int ny, int nz, long long warmup, long long steps, int threads, bool shuffled,
        bool sorted) {
  dem::DemSystem<Dim> s;
  dem::Material m;
  m.name = "particle";
  m.young_pa = 8.7e9;
  m.poisson = 0.3;
  m.friction = 0.3;
  s.materials = {m};
  const double r = kDiameter / 2;
  // Lattice: fcc with cube edge a = √2 · spacing in 3D; hexagonal rows in 2D.
  std::vector<Vec<Dim>> points;
  Vec<Dim> hi;
  if constexpr (Dim == 3) {
    const double a = std::sqrt(2.0) * kSpacing;
    const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j)
        for (int k = 0; k < nz; ++k)
          for (const auto& b : basis)
            points.push_back(Vec3(r + a * (i + b[0]), r + a * (j + b[1]), r + a * (k + b[2])));
    hi = Vec3(a * nx + r, a * ny + r, a * nz * 2);  // head room above the bed
  } else {
    const double dy = kSpacing * std::sqrt(3.0) / 2;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) points.push_back(Vec2(r + kSpacing * (i + 0.5 * (j % 2)), r + dy * j));
    hi = Vec2(kSpacing * (nx + 0.5) + r, dy * ny * 2);
  }
  s.settings.domain_lo = Vec<Dim>::Zero();
  s.settings.domain_hi = hi;
  Vec<Dim> g = Vec<Dim>::Zero();
  g[Dim - 1] = -9.81;
  s.settings.gravity = g;
  s.settings.time_step_s = 5e-9;
  s.settings.tolerance_m = 0.05 * kDiameter;
  s.settings.rebuild_distance_m = 0.05 * kDiameter;
  s.walls = dem::make_box<Dim>("box", Vec<Dim>::Zero(), hi, 0);
  if (shuffled) std::shuffle(points.begin(), points.end(), std::mt19937_64(12345));
  for (const auto& p : points) s.particles.add(p, r, kDensity, 0, 0);
  ThreadPool pool(threads);
  s.settings.reject_initial_overlap = false;  // the lattice overlaps by 0.1 % of d, as in LIGGGHTS
  s.settings.sort_at_rebuild = sorted;
  s.initialize(pool);
  s.advance(warmup, pool);
  Stopwatch watch;
  const std::clock_t cpu_start = std::clock();
  double contact_steps = 0, wall_contact_steps = 0;  // summed over the timed steps
  for (long long k = 0; k < steps; ++k) {
    s.advance(1, pool);
    contact_steps += double(s.counters().contacts);
    wall_contact_steps += double(s.counters().wall_contacts);
  }
  const double seconds = watch.seconds();
  const double cpu_seconds = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  std::printf("  time in contact forces %.3f s, motion %.3f s, search %.3f s, %lld rebuilds\n",
              s.timers.total("contact"), s.timers.total("motion"), s.timers.total("search"),
              s.counters().rebuilds);
  const double n = double(s.particles.size());
  std::printf("pfdem %dD bed: %zu particles, %.2f listed pairs/particle, %.2f contacts/particle and %.2f wall contacts/particle (mean over the timed steps), "
              "%lld steps in %.3f s on %d thread(s): %.4g particle-steps/s (%.4g per CPU second)\n",
              Dim, s.particles.size(), double(s.counters().listed_pairs) / n,
              contact_steps / (n * double(steps)),
              wall_contact_steps / (n * double(steps)), steps, seconds, threads,
              n * double(steps) / seconds, n * double(steps) / cpu_seconds);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 7) {
    std::fprintf(stderr, "usage: %s DIM NX NY NZ WARMUP_STEPS STEPS [THREADS] [shuffled] [sorted]\n",
                 argv[0]);
    return 2;
  }
  const int dim = std::atoi(argv[1]), nx = std::atoi(argv[2]), ny = std::atoi(argv[3]),
            nz = std::atoi(argv[4]);
  const long long warmup = std::atoll(argv[5]), steps = std::atoll(argv[6]);
  const int threads = argc > 7 ? std::atoi(argv[7]) : 1;
  bool shuffled = false, sorted = false;
  for (int a = 8; a < argc; ++a) {
    shuffled |= std::string(argv[a]) == "shuffled";
    sorted |= std::string(argv[a]) == "sorted";
  }
  return dim == 2 ? run<2>(nx, ny, nz, warmup, steps, threads, shuffled, sorted)
                  : run<3>(nx, ny, nz, warmup, steps, threads, shuffled, sorted);
}
