// The GPU solver in a build without CUDA (CMake found no nvcc): `--device gpu` exits 2 with this
// reason (InputError), and the gpu tests skip. The CPU solver is unaffected.
#include "gpu_dns.hpp"
#include "pfdem/core/errors.hpp"

namespace pfdem::ch3 {

std::string gpu_unavailable_reason() {
  return "this build has no CUDA (nvcc was not found by CMake)";
}

GpuDeviceInfo gpu_device_info() { return {}; }

void require_gpu() { throw InputError("--device", "gpu", "cpu: " + gpu_unavailable_reason()); }

// No device state without CUDA: the constructors throw before any member could be used.
struct GpuPoisson::Impl {};
GpuPoisson::GpuPoisson(const Grid&) { require_gpu(); }
GpuPoisson::~GpuPoisson() = default;
void GpuPoisson::solve(std::vector<double>&) {}
double GpuPoisson::time_solve(int) { return 0; }

struct GpuDns::Impl {};
GpuDns::GpuDns(const FractionalStep&, const DuctStatistics&) { require_gpu(); }
GpuDns::~GpuDns() = default;
void GpuDns::advance() {}
void GpuDns::sample_statistics() {}
HistoryValues GpuDns::history() { return {}; }
void GpuDns::download(FractionalStep&) const {}
void GpuDns::download(DuctStatistics&) const {}
double GpuDns::time() const { return 0; }
double GpuDns::dt() const { return 0; }
long long GpuDns::step() const { return 0; }
size_t GpuDns::device_bytes() const { return 0; }
double GpuDns::time_poisson(int) { return 0; }

}  // namespace pfdem::ch3
