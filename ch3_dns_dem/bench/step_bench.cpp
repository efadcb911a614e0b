// Speed of the ch3 DNS (DESIGN §4: measured here, never asserted in a test): time per fractional
// step on a given grid, the Poisson solve's share, and the memory bandwidth the step reaches
// against a measured copy bandwidth (CPU) or the device's peak memory bandwidth (GPU: 3.35 TB/s on
// an H100 SXM, 4.9 TB/s on an H200, from its memory clock and bus width).
//   ch3_dns_bench [nx ny nz] [steps] [threads] [cpu|gpu]   (default 320 200 200, 10, 2, cpu)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include "gpu/gpu_dns.hpp"
#include "initial_condition.hpp"
#include "operators.hpp"
#include "pfdem/core/timer.hpp"
#include "time_integration.hpp"

using namespace pfdem;
using namespace pfdem::ch3;

namespace {

// Copy bandwidth (bytes read + written per second) of `threads` threads on arrays of `n` doubles.
double copy_bandwidth(size_t n, int threads) {
  std::vector<double> a(n, 1.0), b(n, 0.0);
  const Threads pool(threads);
  double best = 1e30;
  for (int rep = 0; rep < 5; ++rep) {
    Stopwatch sw;
    pool.for_slabs(0, threads, [&](int t, int, int) {
      const size_t b0 = n * size_t(t) / size_t(threads), b1 = n * size_t(t + 1) / size_t(threads);
      std::memcpy(b.data() + b0, a.data() + b0, (b1 - b0) * sizeof(double));
    });
    best = std::min(best, sw.seconds());
  }
  return 2.0 * double(n) * sizeof(double) / best;
}

}  // namespace

// Traffic of a step outside the transforms, counted from the kernels in time_integration.cpp
// (the GPU kernels are the same passes): convective bound (read 3 fields), u* (read 6, write 3),
// predictor (read 9, write 3), divergence (read 3, write 1), correction (read 1 + 3, write 3),
// pressure scaling (read 1, write 1): 40 passes over a padded field.
constexpr double kStepPasses = 40.0;
// Least traffic of the GPU Poisson solve as timed (gpu_dns.cu): the divergence kernel that
// writes the reordered right-hand side (read 3, write 1), then 6 real transforms and 6
// reorder/twiddle/division kernels that each read and write the field once (a complex half
// spectrum counts as one real field): 28 passes; the rest of the step is the other 36 passes.
constexpr double kPoissonPasses = 28.0;
constexpr double kGpuOtherPasses = kStepPasses - 4.0;

int bench_gpu(const Grid& g, FractionalStep& dns, int steps) {
  DuctStatistics stats(g, dns.flow().nu, {});
  GpuDns gpu(dns, stats);
  const GpuDeviceInfo device = gpu_device_info();
  const double peak = device.peak_bandwidth_B_s;
  std::printf("device %s, peak memory bandwidth %.2f TB/s\n", device.name.c_str(), peak * 1e-12);
  std::printf("GPU state %.2f GB\n", double(gpu.device_bytes()) * 1e-9);
  for (int s = 0; s < 3; ++s) gpu.advance();  // Euler start step and warm-up
  Stopwatch run;
  for (int s = 0; s < steps; ++s) gpu.advance();
  gpu.history();  // synchronises
  const double per_step = run.seconds() / steps;
  const double per_solve = gpu.time_poisson(10);
  const double step_bytes = kGpuOtherPasses * double(g.size()) * sizeof(double);
  const double poisson_bytes = kPoissonPasses * double(g.cells()) * sizeof(double);
  const double other = std::max(per_step - per_solve, 1e-12);
  std::printf("time per step        %.3f ms  (%d steps, dt = %.3e s)\n", per_step * 1e3, steps,
              gpu.dt());
  std::printf("Poisson solve        %.3f ms  (%.0f %% of the step; incl. the divergence kernel)\n",
              per_solve * 1e3, 100.0 * per_solve / per_step);
  std::printf("Poisson traffic      %.2f GB counted: %.0f GB/s = %.0f %% of the peak\n",
              poisson_bytes * 1e-9, poisson_bytes / per_solve * 1e-9,
              100.0 * poisson_bytes / per_solve / peak);
  std::printf("other kernels        %.3f ms, %.2f GB counted: %.0f GB/s = %.0f %% of the peak\n",
              other * 1e3, step_bytes * 1e-9, step_bytes / other * 1e-9,
              100.0 * step_bytes / other / peak);
  std::printf("whole step           %.0f GB/s = %.0f %% of the peak\n",
              (step_bytes + poisson_bytes) / per_step * 1e-9,
              100.0 * (step_bytes + poisson_bytes) / per_step / peak);
  const HistoryValues h = gpu.history();
  std::printf("max |div| after step %.3e 1/s (relative %.1e)\n", h.max_divergence,
              h.max_divergence * g.dy / h.max_velocity);
  return 0;
}

int main(int argc, char** argv) {
  const int nx = argc > 3 ? std::atoi(argv[1]) : 320;
  const int ny = argc > 3 ? std::atoi(argv[2]) : 200;
  const int nz = argc > 3 ? std::atoi(argv[3]) : 200;
  const int steps = argc > 4 ? std::atoi(argv[4]) : 10;
  const int threads = argc > 5 ? std::atoi(argv[5]) : 2;
  const bool gpu = argc > 6 && std::strcmp(argv[6], "gpu") == 0;
  if (gpu && !gpu_unavailable_reason().empty()) {
    std::fprintf(stderr, "ch3_dns_bench: no GPU solver here: %s\n", gpu_unavailable_reason().c_str());
    return 2;
  }
  // The thesis duct: h = 0.02 m, water, Re_τ = 300, 4πh × h × h.
  const double h = 0.02, nu = 1.004e-6, re_tau = 300.0, u_tau = re_tau * nu / h;
  const Grid g(nx, ny, nz, 4.0 * 3.141592653589793 * h, h, h);
  Stopwatch setup;
  FractionalStep dns(g, {nu, 4.0 * u_tau * u_tau / h}, {}, threads);
  set_laminar_with_perturbation(g, dns.velocity(), 14.7 * u_tau, {0.2, 8, 8, 1}, dns.threads());
  dns.start();
  std::printf("grid %d x %d x %d (%zu cells, padded %zu), %d threads, setup %.2f s\n", nx, ny, nz,
              g.cells(), g.size(), threads, setup.seconds());
  if (gpu) return bench_gpu(g, dns, steps);
  dns.advance();  // the Euler start step is not timed
  Stopwatch run;
  for (int s = 0; s < steps; ++s) dns.advance();
  const double per_step = run.seconds() / steps;
  // The Poisson solve alone (forward + backward transform and the division).
  PoissonSolver poisson(g, threads);
  std::fill(poisson.data(), poisson.data() + g.cells(), 1e-3);
  Stopwatch ps;
  for (int s = 0; s < 3; ++s) poisson.solve();
  const double per_solve = ps.seconds() / 3;
  const double bytes = kStepPasses * double(g.size()) * sizeof(double);
  const double bw_step = bytes / std::max(per_step - per_solve, 1e-12);
  const double bw_copy = copy_bandwidth(g.size() * 4, threads);
  std::printf("time per step        %.3f s  (%d steps, dt = %.3e s, kappa = %.2f)\n", per_step,
              steps, dns.dt(), dns.kappa());
  std::printf("Poisson solve        %.3f s  (%.0f %% of the step)\n", per_solve,
              100.0 * per_solve / per_step);
  std::printf("other kernels        %.3f s, %.2f GB/s for %.2f GB moved\n", per_step - per_solve,
              bw_step * 1e-9, bytes * 1e-9);
  std::printf("copy bandwidth       %.2f GB/s (memcpy, %d threads): kernels reach %.0f %%\n",
              bw_copy * 1e-9, threads, 100.0 * bw_step / bw_copy);
  std::printf("max |div| after step %.3e 1/s\n", max_divergence(g, dns.velocity(), dns.threads()));
  return 0;
}
