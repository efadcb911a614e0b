// Test of ch3_dns_dem/src/poisson_passes.hpp on the CPU: the cuFFT Poisson pipeline of
// gpu/gpu_dns.cu replayed with FFTW's strided real transforms in place of cuFFT's (same layouts,
// strides and batches) solves L p = rhs as PoissonSolver does, to round-off. This checks the
// index algebra of the GPU solver where no GPU is present.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "gpu_replay.hpp"
#include "pfdem/core/rng.hpp"
#include "poisson.hpp"

namespace pfdem::ch3 {
namespace {

TEST(Ch3PoissonPasses, ReplayedGpuPipelineEqualsFftwSolver) {
  for (const Grid& g : {Grid(16, 12, 10, 2.0, 1.0, 0.9), Grid(18, 15, 13, 1.0, 0.7, 0.5)}) {
    Rng rng(5);
    std::vector<double> rhs(g.cells());
    double mean = 0;
    for (auto& x : rhs) mean += (x = rng.uniform(-1.0, 1.0));
    mean /= double(rhs.size());
    for (auto& x : rhs) x -= mean;
    PoissonSolver cpu(g, 1);
    std::copy(rhs.begin(), rhs.end(), cpu.data());
    cpu.solve();
    std::vector<double> a(g.cells()), got(g.cells());
    test::replay(ReorderZ{g, rhs.data(), a.data()});
    test::ReplayPoisson(g).solve(a.data(), got.data());
    double d = 0, s = 0;
    for (size_t c = 0; c < g.cells(); ++c)
      d = std::max(d, std::abs(got[c] - cpu.data()[c])), s = std::max(s, std::abs(cpu.data()[c]));
    std::printf("%d x %d x %d: GPU pipeline (FFTW replay) vs FFTW solver, max relative %.2e\n",
                g.nx, g.ny, g.nz, d / s);
    EXPECT_LT(d / s, 1e-13);
  }
}

}  // namespace
}  // namespace pfdem::ch3
