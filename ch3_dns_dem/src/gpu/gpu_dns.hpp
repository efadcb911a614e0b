// The DNS time step of time_integration.hpp on the GPU (CUDA, `--device gpu`), with the Poisson
// solve of poisson.hpp done by cuFFT. The state lives on the device: u^n, u^{n−1}, u*, the
// pressure, the transform buffers and the statistics sums; a step copies one scalar (the
// convective bound that sets Δt) to the host and no field. The discretisation is the CPU's: the
// kernels call the PFDEM_HD point functions of operators.hpp, time_integration.hpp (one-leg
// extrapolation and predictor), statistics.hpp and dct.hpp, and the step is planned by the same
// plan_step(). Fields are copied only for checkpoints, snapshots and the final statistics.
//
// Poisson solve (Eq. 3.3), the separable transform {FFT in x, DCT-II in y and z} of the CPU
// solver built from cuFFT real transforms: DCT-II/III by Makhoul's reorder + real FFT + twiddle
// (dct.hpp). The z and y transforms are strided batches (the transformed index is the slowest
// one, the batch index contiguous), and the reorder/twiddle kernels move the transformed axis
// between passes, so every kernel reads and writes with x fastest (coalesced).
//
// Without CUDA (gpu_dns_unavailable.cpp) or without a GPU, constructing either class throws
// InputError("--device", "gpu", …): the program exits 2 with the reason.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "grid.hpp"
#include "statistics.hpp"
#include "time_integration.hpp"

namespace pfdem::ch3 {

// Empty when a CUDA device can be used; otherwise why not (no CUDA build, no device).
std::string gpu_unavailable_reason();
// Name and peak memory bandwidth [B/s] (2 × memory clock × bus width) of device 0, the bound
// ch3_dns_bench reports against; {"", 0} without a GPU.
struct GpuDeviceInfo {
  std::string name;
  double peak_bandwidth_B_s = 0;
};
GpuDeviceInfo gpu_device_info();
// Throws InputError("--device", "gpu", …) when gpu_unavailable_reason() is not empty.
void require_gpu();

// The cuFFT Poisson solver alone, for tests and timing: same right-hand side, solution and
// layout (i + nx(j + ny k)) as PoissonSolver.
class GpuPoisson {
 public:
  explicit GpuPoisson(const Grid& g);
  ~GpuPoisson();
  GpuPoisson(const GpuPoisson&) = delete;
  GpuPoisson& operator=(const GpuPoisson&) = delete;
  // Copies `data` to the device, solves, copies the solution back.
  void solve(std::vector<double>& data);
  // Device time of one solve (transforms, division, reorders) [s], mean over `reps`.
  double time_solve(int reps);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

class GpuDns {
 public:
  // Uploads the state of `cpu` (after start() or load()) and the sums of `stats`.
  GpuDns(const FractionalStep& cpu, const DuctStatistics& stats);
  ~GpuDns();
  GpuDns(const GpuDns&) = delete;
  GpuDns& operator=(const GpuDns&) = delete;

  void advance();            // one fractional step, as FractionalStep::advance()
  void sample_statistics();  // as DuctStatistics::sample()
  HistoryValues history();   // the scalars of DuctOutput::history()

  // Copies the state into `cpu` (fields, pressure, clock) and the sums into `stats`.
  void download(FractionalStep& cpu) const;
  void download(DuctStatistics& stats) const;

  double time() const;
  double dt() const;
  long long step() const;
  size_t device_bytes() const;
  // Device time of one Poisson solve on the current right-hand side buffers [s] (benchmark).
  double time_poisson(int reps);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace pfdem::ch3
