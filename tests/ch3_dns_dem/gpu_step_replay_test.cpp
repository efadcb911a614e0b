// Test of the GPU time step's passes (ch3_dns_dem/src/step_passes.hpp with poisson_passes.hpp) on
// the CPU: replayed in GpuDns's order (gpu_replay.hpp), ten steps from a perturbed duct state
// give FractionalStep's velocity and pressure to 1e-12 relative — the check that the GPU test
// makes on the device (tests/ch3_dns_dem/gpu), here without a GPU.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gpu_replay.hpp"
#include "initial_condition.hpp"

namespace pfdem::ch3 {
namespace {

double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0, s = 0;
  for (size_t i = 0; i < a.size(); ++i)
    d = std::max(d, std::abs(a[i] - b[i])), s = std::max(s, std::abs(b[i]));
  return s > 0 ? d / s : d;
}

TEST(Ch3GpuStepReplay, TenStepsEqualTheCpuSolver) {
  const double h = 0.02, nu = 1.004e-6, u_tau = 300.0 * nu / h;
  const Grid g(24, 14, 13, 4.0 * 3.141592653589793 * h, h, h);
  FractionalStep cpu(g, {nu, 4.0 * u_tau * u_tau / h}, {}, 1);
  set_laminar_with_perturbation(g, cpu.velocity(), 14.7 * u_tau, {0.3, 12, 4, 5}, cpu.threads());
  cpu.start();
  test::ReplayStep gpu(cpu);
  for (int s = 0; s < 10; ++s) {
    cpu.advance();
    gpu.advance();
  }
  const double eu = max_relative_difference(gpu.velocity().u, cpu.velocity().u);
  const double ev = max_relative_difference(gpu.velocity().v, cpu.velocity().v);
  const double ew = max_relative_difference(gpu.velocity().w, cpu.velocity().w);
  const double ep = max_relative_difference(
      gpu.pressure(), std::vector<double>(cpu.pressure(), cpu.pressure() + g.cells()));
  std::printf(
      "GPU passes replayed, 10 steps %d x %d x %d: max relative difference u %.2e, v %.2e, "
      "w %.2e, p %.2e (t = %.6e s)\n",
      g.nx, g.ny, g.nz, eu, ev, ew, ep, gpu.time());
  EXPECT_NEAR(gpu.time(), cpu.time(), 1e-14 * cpu.time());
  EXPECT_LT(eu, 1e-12);
  EXPECT_LT(ev, 1e-12);
  EXPECT_LT(ew, 1e-12);
  EXPECT_LT(ep, 1e-12);
}

}  // namespace
}  // namespace pfdem::ch3
