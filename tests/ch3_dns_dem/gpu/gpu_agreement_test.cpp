// GPU tests of the ch3 DNS (DESIGN §7 label `gpu`, issue 7): the cuFFT Poisson solve agrees with
// the FFTW solver to round-off, and from the same perturbed duct state ten fractional steps on
// the CPU and on the GPU give the same velocity and pressure to 1e-12 relative; the statistics
// sums and history scalars agree too. Every test skips with the reason where no GPU is present.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "gpu/gpu_dns.hpp"
#include "initial_condition.hpp"
#include "operators.hpp"
#include "pfdem/core/errors.hpp"
#include "pfdem/core/rng.hpp"
#include "poisson.hpp"
#include "statistics.hpp"
#include "time_integration.hpp"

namespace pfdem::ch3 {
namespace {

#define SKIP_WITHOUT_GPU()                                           \
  do {                                                               \
    const std::string why = gpu_unavailable_reason();                \
    if (!why.empty()) GTEST_SKIP() << "no GPU solver here: " << why; \
  } while (0)

double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0, s = 0;
  for (size_t i = 0; i < a.size(); ++i)
    d = std::max(d, std::abs(a[i] - b[i])), s = std::max(s, std::abs(b[i]));
  return s > 0 ? d / s : d;
}

TEST(Ch3Gpu, CufftPoissonEqualsFftwToRoundOff) {
  SKIP_WITHOUT_GPU();
  // Even and odd cell counts (the DCT reorder differs), unequal spacings.
  for (const Grid& g : {Grid(32, 24, 20, 2.0, 1.0, 0.9), Grid(18, 15, 13, 1.0, 0.7, 0.5)}) {
    Rng rng(11);
    std::vector<double> rhs(g.cells());
    double mean = 0;
    for (auto& x : rhs) mean += (x = rng.uniform(-1.0, 1.0));
    mean /= double(rhs.size());
    for (auto& x : rhs) x -= mean;
    PoissonSolver cpu(g, 1);
    std::copy(rhs.begin(), rhs.end(), cpu.data());
    cpu.solve();
    const std::vector<double> expected(cpu.data(), cpu.data() + g.cells());
    GpuPoisson gpu(g);
    std::vector<double> got = rhs;
    gpu.solve(got);
    const double err = max_relative_difference(got, expected);
    std::printf("Poisson %d x %d x %d: cuFFT vs FFTW max relative difference %.2e\n", g.nx, g.ny,
                g.nz, err);
    EXPECT_LT(err, 1e-13);
  }
}

// A perturbed laminar duct at Re_τ = 300 on a coarse grid, projected (u^0).
FractionalStep perturbed_duct(const Grid& g) {
  const double nu = 1.004e-6, h = g.ly, u_tau = 300.0 * nu / h;
  FractionalStep dns(g, {nu, 4.0 * u_tau * u_tau / h}, {}, 1);
  set_laminar_with_perturbation(g, dns.velocity(), 14.7 * u_tau, {0.3, 12, 4, 5}, dns.threads());
  dns.start();
  return dns;
}

TEST(Ch3Gpu, TenStepsEqualTheCpuTo1e12) {
  SKIP_WITHOUT_GPU();
  const double h = 0.02;
  const Grid g(48, 24, 22, 4.0 * 3.141592653589793 * h, h, h);
  FractionalStep cpu = perturbed_duct(g);
  FractionalStep from_gpu = perturbed_duct(g);
  DuctStatistics cpu_stats(g, cpu.flow().nu, {{0.05, 0.2}, {0.5, 0.5}});
  DuctStatistics gpu_stats = cpu_stats;
  GpuDns gpu(from_gpu, gpu_stats);
  for (int s = 0; s < 10; ++s) {
    cpu.advance();
    gpu.advance();
    cpu_stats.sample(cpu.velocity(), cpu.threads());
    gpu.sample_statistics();
  }
  gpu.download(from_gpu);
  gpu.download(gpu_stats);
  const double eu = max_relative_difference(from_gpu.velocity().u, cpu.velocity().u);
  const double ev = max_relative_difference(from_gpu.velocity().v, cpu.velocity().v);
  const double ew = max_relative_difference(from_gpu.velocity().w, cpu.velocity().w);
  const std::vector<double> pc(cpu.pressure(), cpu.pressure() + g.cells());
  const std::vector<double> pg(from_gpu.pressure(), from_gpu.pressure() + g.cells());
  const double ep = max_relative_difference(pg, pc);
  std::printf(
      "10 steps %d x %d x %d: t = %.6e s (cpu %.6e), max relative difference u %.2e, "
      "v %.2e, w %.2e, p %.2e\n",
      g.nx, g.ny, g.nz, gpu.time(), cpu.time(), eu, ev, ew, ep);
  EXPECT_EQ(gpu.step(), cpu.step());
  EXPECT_NEAR(gpu.time(), cpu.time(), 1e-12 * cpu.time());
  EXPECT_LT(eu, 1e-12);
  EXPECT_LT(ev, 1e-12);
  EXPECT_LT(ew, 1e-12);
  EXPECT_LT(ep, 1e-12);
  // Statistics sums and the history scalars (different summation order: round-off).
  const CrossSection a = gpu_stats.raw(), b = cpu_stats.raw();
  const double es =
      std::max(max_relative_difference(a.U, b.U), max_relative_difference(a.uu, b.uu));
  const auto ra = gpu_stats.two_point(), rb = cpu_stats.two_point();
  const double er =
      std::max(max_relative_difference(ra[0], rb[0]), max_relative_difference(ra[1], rb[1]));
  std::printf("statistics: U, uu %.2e; R_ww %.2e; wall shear %.6e vs %.6e\n", es, er,
              gpu_stats.mean_wall_shear(), cpu_stats.mean_wall_shear());
  EXPECT_LT(es, 1e-10);
  EXPECT_LT(er, 1e-10);
  EXPECT_NEAR(gpu_stats.mean_wall_shear(), cpu_stats.mean_wall_shear(),
              1e-10 * std::abs(cpu_stats.mean_wall_shear()));
  const HistoryValues hv = gpu.history();
  EXPECT_NEAR(hv.bulk_velocity, bulk_velocity(g, cpu.velocity(), cpu.threads()), 1e-10);
  EXPECT_NEAR(hv.kinetic_energy, kinetic_energy(g, cpu.velocity(), cpu.threads()),
              1e-10 * kinetic_energy(g, cpu.velocity(), cpu.threads()));
  EXPECT_LT(hv.max_divergence * g.dy / hv.max_velocity, 1e-12);
}

TEST(Ch3Gpu, WithoutAGpuTheConstructorSaysWhy) {
  if (gpu_unavailable_reason().empty()) GTEST_SKIP() << "a GPU is present";
  const Grid g(8, 6, 6, 1.0, 1.0, 1.0);
  EXPECT_THROW(GpuPoisson{g}, InputError);
}

}  // namespace
}  // namespace pfdem::ch3
