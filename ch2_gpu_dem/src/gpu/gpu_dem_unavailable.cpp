// The GPU simulator in a build without CUDA (no nvcc found at configure time): it cannot run, and
// `--sim gpu` says so (InputError → exit 2). The CPU simulators are unaffected.
#include "pfdem/core/errors.hpp"
#include "src/gpu/gpu_dem.hpp"

namespace pfdem::ch2 {

std::string gpu_unavailable_reason() { return "this build has no CUDA (nvcc was not found by CMake)"; }

void require_gpu() { throw InputError("--sim", "gpu", "cpu or cpu-mt: " + gpu_unavailable_reason()); }

// No device state without CUDA; every member is unreachable: the constructor throws the same
// InputError as require_gpu().
template <int Dim>
struct GpuDem<Dim>::Impl {};

template <int Dim>
GpuDem<Dim>::GpuDem(const dem::DemSystem<Dim>&) {
  require_gpu();
}
template <int Dim>
GpuDem<Dim>::~GpuDem() = default;
template <int Dim>
void GpuDem<Dim>::set_damping(double) {}
template <int Dim>
void GpuDem<Dim>::advance(long long) {}
template <int Dim>
void GpuDem<Dim>::download_particles(dem::DemSystem<Dim>&) const {}
template <int Dim>
void GpuDem<Dim>::download_contacts(dem::DemSystem<Dim>&) const {}
template <int Dim>
double GpuDem<Dim>::time_s() const { return 0; }
template <int Dim>
long long GpuDem<Dim>::step() const { return 0; }
template <int Dim>
dem::DemCounters GpuDem<Dim>::counters() { return {}; }
template <int Dim>
double GpuDem<Dim>::rebuild_seconds() { return 0; }
template <int Dim>
dem::DemEnergy GpuDem<Dim>::energy() const { return {}; }
template <int Dim>
double GpuDem<Dim>::time_motion(long long) const { return 0; }
template <int Dim>
void GpuDem<Dim>::advance_profiled(long long) {}
template <int Dim>
size_t GpuDem<Dim>::device_bytes() const { return 0; }

template class GpuDem<2>;
template class GpuDem<3>;

}  // namespace pfdem::ch2
