// The `gpu` simulator of chapter 2 (the thesis's Trubal-new-p, Fig. 2.6, rebuilt for a modern
// GPU): the same model as DemSystem (contact laws, histories, walls, Eq. 2.8–2.12, double
// precision), run entirely on the device. Plain C++ header: the run loop (g++) includes it; the
// implementation is gpu_dem.cu (built when CUDA is found) or gpu_dem_unavailable.cpp.
//
// Algorithm (gpu_dem.cu has the details and the reasons):
//   rebuild (rare): cell key per particle → CUB radix sort → particle arrays reordered by cell →
//     per particle a full neighbour list (CSR: count, CUB scan, fill) of partners with gap < 2 TOL,
//     ordered by partner id, histories carried over from the old list by partner id; wall slots;
//     work lists (counts + CUB scans) of the pairs each particle owns and of the occupied slots;
//   step (two kernels, captured in CUDA graphs of 2^k steps): one thread per contact evaluates
//     each pair once, at the entry of its lower id, and each occupied wall slot, storing the
//     force at the entry or slot; then one thread per particle sums its wall and pair forces in
//     DemSystem's order (no atomics) and integrates, Eq. 2.11–2.12, reading the state of step n
//     from one buffer and writing step n+1 to the other;
//   check (every batch of steps): largest displacement since the rebuild and speed (CUB block
//     reduction) read back; rebuild when a particle moved more than XRES or a moving wall did.
#pragma once

#include <memory>
#include <string>

#include "pfdem/dem/system.hpp"

namespace pfdem::ch2 {

// Empty when the GPU simulator can run here; otherwise why not (built without CUDA, or the CUDA
// runtime reports no device).
std::string gpu_unavailable_reason();

// Throws InputError("--sim", "gpu", reason) when the GPU simulator cannot run here.
void require_gpu();

template <int Dim>
class GpuDem {
 public:
  // Uploads `state` (particles, walls, materials, model, settings, time, the contact histories of
  // its lists). `state` must be initialized (DemSystem::initialize).
  explicit GpuDem(const dem::DemSystem<Dim>& state);
  ~GpuDem();
  GpuDem(const GpuDem&) = delete;
  GpuDem& operator=(const GpuDem&) = delete;

  // Global damping rate β/m (Eq. 2.8); the case changes it when settling ends.
  void set_damping(double rate_1_s);
  // Advances `steps` steps. Throws RuntimeFailure on blow-up (non-finite state, a particle out of
  // the domain, overlap beyond max_overlap_fraction), found at the end of a batch of steps.
  void advance(long long steps);

  // Copies time, step, positions, velocities, angular velocities and forces into `into` (the
  // system it was built from: same particle order, by id).
  void download_particles(dem::DemSystem<Dim>& into) const;
  // Also the contact lists and histories (for checkpoints), via DemSystem::adopt_contacts.
  void download_contacts(dem::DemSystem<Dim>& into) const;

  double time_s() const;
  long long step() const;
  // Contacts of the last step, rebuilds, listed pairs (each pair once) and the largest overlap
  // ratio since the last call of counters().
  dem::DemCounters counters();
  // Device time spent in rebuilds since the upload (its own rebuild excluded), in seconds.
  double rebuild_seconds();
  dem::DemEnergy energy() const;
  // Wall time of `steps` launches of the integration alone (Eq. 2.11–2.12 on scratch copies of
  // the state with the last forces): the "motion" part of Tables 2.3–2.6.
  double time_motion(long long steps) const;
  // A rebuild and `steps` steps between cudaProfilerStart/Stop, for Nsight Compute's
  // --profile-from-start off (scripts/gpu_build_and_test.sh profile); without a profiler these
  // are plain steps.
  void advance_profiled(long long steps);
  // Device memory held (bytes) and its share per particle, neighbour lists and histories included.
  size_t device_bytes() const;

  struct Impl;  // device state (gpu_dem.cu); public only because nvcc's kernel stubs name it

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace pfdem::ch2
