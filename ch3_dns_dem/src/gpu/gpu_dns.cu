// CUDA port of the ch3 DNS step (see gpu_dns.hpp). Kernels are one thread per grid point with x
// fastest, so neighbouring threads touch neighbouring words; every point formula is the CPU's
// PFDEM_HD function. Reductions use a fixed launch shape and a fixed combination order, so a run
// is deterministic.
#include <cuda_runtime.h>
#include <cufft.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "dct.hpp"
#include "gpu_dns.hpp"
#include "operators.hpp"
#include "pfdem/core/errors.hpp"
#include "pfdem/core/log.hpp"
#include "poisson_passes.hpp"
#include "step_passes.hpp"

namespace pfdem::ch3 {

namespace {

void check(cudaError_t e, const char* what) {
  if (e != cudaSuccess)
    throw RuntimeFailure(format("CUDA: {} failed: {}", what, cudaGetErrorString(e)));
}
void check(cufftResult r, const char* what) {
  if (r != CUFFT_SUCCESS)
    throw RuntimeFailure(format("cuFFT: {} failed (cufftResult {})", what, int(r)));
}

template <typename T>
class DeviceArray {
 public:
  DeviceArray() = default;
  explicit DeviceArray(size_t n) : n_(n) {
    check(cudaMalloc(&p_, std::max<size_t>(n, 1) * sizeof(T)), "cudaMalloc");
    check(cudaMemset(p_, 0, std::max<size_t>(n, 1) * sizeof(T)), "cudaMemset");
  }
  ~DeviceArray() {
    if (p_) cudaFree(p_);
  }
  DeviceArray(DeviceArray&& o) noexcept : p_(std::exchange(o.p_, nullptr)), n_(o.n_) {}
  DeviceArray& operator=(DeviceArray&& o) noexcept {
    std::swap(p_, o.p_);
    std::swap(n_, o.n_);
    return *this;
  }
  DeviceArray(const DeviceArray&) = delete;
  DeviceArray& operator=(const DeviceArray&) = delete;
  T* get() const { return p_; }
  size_t size() const { return n_; }
  size_t bytes() const { return n_ * sizeof(T); }
  void upload(const T* host) {
    check(cudaMemcpy(p_, host, bytes(), cudaMemcpyHostToDevice), "upload");
  }
  void download(T* host) const {
    check(cudaMemcpy(host, p_, bytes(), cudaMemcpyDeviceToHost), "download");
  }
  void upload(const std::vector<T>& host) {
    if (host.size() != n_) throw RuntimeFailure("GPU upload: size mismatch");
    upload(host.data());
  }

 private:
  T* p_ = nullptr;
  size_t n_ = 0;
};

constexpr int kThreads = 256;
int blocks_for(size_t n) { return int((n + kThreads - 1) / kThreads); }

// ---------------------------------------------------------------- reductions (sum or max)

constexpr int kReduceBlocks = 512;

// max that keeps a NaN (a blow-up must not be hidden by the reduction).
__device__ __forceinline__ double nan_max(double a, double b) { return (b > a || b != b) ? b : a; }

template <typename F, bool IsMax>
__global__ void reduce_partial(size_t count, F f, double* partial) {
  __shared__ double s[kThreads];
  double acc = 0.0;
  for (size_t c = size_t(blockIdx.x) * blockDim.x + threadIdx.x; c < count;
       c += size_t(gridDim.x) * blockDim.x) {
    const double x = f(c);
    acc = IsMax ? nan_max(acc, x) : acc + x;
  }
  s[threadIdx.x] = acc;
  __syncthreads();
  for (int w = kThreads / 2; w > 0; w /= 2) {
    if (int(threadIdx.x) < w)
      s[threadIdx.x] =
          IsMax ? nan_max(s[threadIdx.x], s[threadIdx.x + w]) : s[threadIdx.x] + s[threadIdx.x + w];
    __syncthreads();
  }
  if (threadIdx.x == 0) partial[blockIdx.x] = s[0];
}

template <bool IsMax>
__global__ void reduce_final(const double* partial, int n, double* out) {
  __shared__ double s[kThreads];
  double acc = 0.0;
  for (int c = threadIdx.x; c < n; c += blockDim.x)
    acc = IsMax ? nan_max(acc, partial[c]) : acc + partial[c];
  s[threadIdx.x] = acc;
  __syncthreads();
  for (int w = kThreads / 2; w > 0; w /= 2) {
    if (int(threadIdx.x) < w)
      s[threadIdx.x] =
          IsMax ? nan_max(s[threadIdx.x], s[threadIdx.x + w]) : s[threadIdx.x] + s[threadIdx.x + w];
    __syncthreads();
  }
  if (threadIdx.x == 0) out[0] = s[0];
}

class Reducer {
 public:
  Reducer() : partial_(kReduceBlocks), result_(1) {}
  template <bool IsMax, typename F>
  double run(size_t count, const F& f) {
    reduce_partial<F, IsMax><<<kReduceBlocks, kThreads>>>(count, f, partial_.get());
    reduce_final<IsMax><<<1, kThreads>>>(partial_.get(), kReduceBlocks, result_.get());
    double r = 0;
    check(cudaMemcpy(&r, result_.get(), sizeof r, cudaMemcpyDeviceToHost), "reduction result");
    return r;
  }

 private:
  DeviceArray<double> partial_, result_;
};

struct Fields {
  const double *u, *v, *w;
};

struct ConvectiveBoundOp {
  Grid g;
  Fields f;
  __device__ double operator()(size_t c) const {
    int i, j, k;
    cell_ijk(g, c, i, j, k);
    return convective_row_sum(g, f.u, f.v, f.w, g.at(i, j, k));
  }
};
struct MaxDivergenceOp {
  Grid g;
  Fields f;
  __device__ double operator()(size_t c) const {
    int i, j, k;
    cell_ijk(g, c, i, j, k);
    return fabs(divergence(g, f.u, f.v, f.w, g.at(i, j, k)));
  }
};
// |u| over the unknowns: u on every cell's x-face, v for j ≥ 1, w for k ≥ 1 (fields.hpp ranges).
struct MaxVelocityOp {
  Grid g;
  Fields f;
  __device__ double operator()(size_t c) const {
    int i, j, k;
    cell_ijk(g, c, i, j, k);
    const size_t n = g.at(i, j, k);
    double m = fabs(f.u[n]);
    if (j > 0) m = nan_max(m, fabs(f.v[n]));
    if (k > 0) m = nan_max(m, fabs(f.w[n]));
    return m;
  }
};
struct EnergyOp {
  Grid g;
  Fields f;
  __device__ double operator()(size_t c) const {
    int i, j, k;
    cell_ijk(g, c, i, j, k);
    const size_t n = g.at(i, j, k);
    double s = f.u[n] * f.u[n];
    if (j > 0) s += f.v[n] * f.v[n];
    if (k > 0) s += f.w[n] * f.w[n];
    return s;
  }
};
struct BulkOp {
  Grid g;
  const double* u;
  __device__ double operator()(size_t c) const {
    int i, j, k;
    cell_ijk(g, c, i, j, k);
    return u[g.at(i, j, k)];
  }
};
// Wall flux ν∂u/∂n·area with ∂u/∂n = u_first/(Δ/2), summed over the y-walls (i, k), then the
// z-walls (i, j); as statistics.cpp wall_shear().
struct WallShearOp {
  Grid g;
  const double* u;
  __device__ double operator()(size_t c) const {
    const size_t ny_walls = size_t(g.nx) * size_t(g.nz);
    if (c < ny_walls) {
      const int i = int(c % size_t(g.nx)), k = int(c / size_t(g.nx));
      return (u[g.at(i, 0, k)] + u[g.at(i, g.ny - 1, k)]) * 2.0 / g.dy * g.dx * g.dz;
    }
    c -= ny_walls;
    const int i = int(c % size_t(g.nx)), j = int(c / size_t(g.nx));
    return (u[g.at(i, j, 0)] + u[g.at(i, j, g.nz - 1)]) * 2.0 / g.dz * g.dx * g.dy;
  }
};

// ---------------------------------------------------------------- passes

template <typename F>
__global__ void for_each_point(size_t count, F f) {
  const size_t c = size_t(blockIdx.x) * blockDim.x + threadIdx.x;
  if (c < count) f(c);
}

// One thread per point of a pass of step_passes.hpp / poisson_passes.hpp.
template <typename F>
void launch(const F& f) {
  const size_t count = f.count();
  for_each_point<<<blocks_for(count), kThreads>>>(count, f);
}

Complex* as_complex(cufftDoubleComplex* p) { return reinterpret_cast<Complex*>(p); }

cufftHandle plan_strided(int n, int stride, int batch, int dist_in, int dist_out, cufftType type) {
  cufftHandle h;
  int len = n, in_embed = n, out_embed = n;
  check(cufftPlanMany(&h, 1, &len, &in_embed, stride, dist_in, &out_embed, stride, dist_out, type,
                      batch),
        "cufftPlanMany");
  return h;
}

std::vector<double> host_eigenvalues(int count, int n, double h, bool periodic) {
  std::vector<double> e(static_cast<size_t>(count));
  for (int m = 0; m < count; ++m) e[size_t(m)] = second_difference_eigenvalue(m, n, h, periodic);
  return e;
}

}  // namespace

// The cuFFT solve of L p = rhs on buffers of its own; the right-hand side arrives z-reordered in
// a(), the solution leaves in the cell layout.
struct PoissonCore {
  Grid g;
  DeviceArray<double> r1, r2, r3;
  DeviceArray<cufftDoubleComplex> c1, c2, c3;
  DeviceArray<double> cz, sz, cy, sy, ex, ey, ez;
  cufftHandle fz = 0, fy = 0, fx = 0, bz = 0, by = 0, bx = 0;
  double norm = 1;

  explicit PoissonCore(const Grid& grid)
      : g(grid),
        r1(g.cells()),
        r2(g.cells()),
        r3(g.cells()),
        c1(size_t(g.nx) * g.ny * (g.nz / 2 + 1)),
        c2(size_t(g.nx) * g.nz * (g.ny / 2 + 1)),
        c3(size_t(g.nx / 2 + 1) * g.ny * g.nz),
        cz(size_t(g.nz)),
        sz(size_t(g.nz)),
        cy(size_t(g.ny)),
        sy(size_t(g.ny)),
        ex(size_t(g.nx / 2 + 1)),
        ey(size_t(g.ny)),
        ez(size_t(g.nz)) {
    const int nx = g.nx, ny = g.ny, nz = g.nz;
    // z: lines of stride nx·ny, one per (i, j), the batch index contiguous; y likewise over
    // (i, q); x: contiguous rows.
    fz = plan_strided(nz, nx * ny, nx * ny, 1, 1, CUFFT_D2Z);
    bz = plan_strided(nz, nx * ny, nx * ny, 1, 1, CUFFT_Z2D);
    fy = plan_strided(ny, nx * nz, nx * nz, 1, 1, CUFFT_D2Z);
    by = plan_strided(ny, nx * nz, nx * nz, 1, 1, CUFFT_Z2D);
    fx = plan_strided(nx, 1, ny * nz, nx, nx / 2 + 1, CUFFT_D2Z);
    bx = plan_strided(nx, 1, ny * nz, nx / 2 + 1, nx, CUFFT_Z2D);
    std::vector<double> c, s;
    auto twiddles = [&](int n, DeviceArray<double>& dc, DeviceArray<double>& ds) {
      c.assign(size_t(n), 0.0), s.assign(size_t(n), 0.0);
      for (int k = 0; k < n; ++k) makhoul_twiddle(k, n, c[size_t(k)], s[size_t(k)]);
      dc.upload(c), ds.upload(s);
    };
    twiddles(nz, cz, sz);
    twiddles(ny, cy, sy);
    ex.upload(host_eigenvalues(nx / 2 + 1, nx, g.dx, true));
    ey.upload(host_eigenvalues(ny, ny, g.dy, false));
    ez.upload(host_eigenvalues(nz, nz, g.dz, false));
    // Unnormalised transforms: forward then backward multiplies by nx · 2ny · 2nz (poisson.cpp).
    norm = 1.0 / (double(nx) * 2.0 * ny * 2.0 * nz);
  }
  ~PoissonCore() {
    for (cufftHandle h : {fz, fy, fx, bz, by, bx})
      if (h) cufftDestroy(h);
  }
  PoissonCore(const PoissonCore&) = delete;
  PoissonCore& operator=(const PoissonCore&) = delete;

  double* a() const { return r1.get(); }
  size_t bytes() const {
    return r1.bytes() + r2.bytes() + r3.bytes() + c1.bytes() + c2.bytes() + c3.bytes();
  }

  // Solution into p (cell layout) from the z-reordered right-hand side in a().
  void solve(double* p) {
    const Twiddles tz{cz.get(), sz.get()}, ty{cy.get(), sy.get()};
    check(cufftExecD2Z(fz, r1.get(), c1.get()), "D2Z z");
    launch(Dct2ZFinish{g, tz, as_complex(c1.get()), r2.get()});
    check(cufftExecD2Z(fy, r2.get(), c2.get()), "D2Z y");
    launch(Dct2YFinish{g, ty, as_complex(c2.get()), r3.get()});
    check(cufftExecD2Z(fx, r3.get(), c3.get()), "D2Z x");
    launch(Divide{g, {ex.get(), ey.get(), ez.get()}, norm, as_complex(c3.get())});
    check(cufftExecZ2D(bx, c3.get(), r3.get()), "Z2D x");
    launch(Dct3YPrepare{g, ty, r3.get(), as_complex(c2.get())});
    check(cufftExecZ2D(by, c2.get(), r2.get()), "Z2D y");
    launch(Dct3ZPrepare{g, tz, r2.get(), as_complex(c1.get())});
    check(cufftExecZ2D(bz, c1.get(), r1.get()), "Z2D z");
    launch(Dct3ZFinish{g, r1.get(), p});
  }
};

std::string gpu_unavailable_reason() {
  int count = 0;
  const cudaError_t e = cudaGetDeviceCount(&count);
  if (e != cudaSuccess) return format("no CUDA device found ({})", cudaGetErrorString(e));
  if (count == 0) return "no CUDA device found";
  return "";
}

GpuDeviceInfo gpu_device_info() {
  if (!gpu_unavailable_reason().empty()) return {};
  cudaDeviceProp prop{};
  int clock_khz = 0, bus_bits = 0;
  check(cudaGetDeviceProperties(&prop, 0), "cudaGetDeviceProperties");
  check(cudaDeviceGetAttribute(&clock_khz, cudaDevAttrMemoryClockRate, 0), "memory clock");
  check(cudaDeviceGetAttribute(&bus_bits, cudaDevAttrGlobalMemoryBusWidth, 0), "memory bus width");
  return {prop.name, 2.0 * clock_khz * 1e3 * bus_bits / 8.0};  // double data rate
}

void require_gpu() {
  const std::string why = gpu_unavailable_reason();
  if (!why.empty()) throw InputError("--device", "gpu", "cpu here: " + why);
}

namespace {
// The passes index points in 32 bits (grid.hpp split_index).
void require_32bit_indices(const Grid& g) {
  if (g.size() >= (size_t(1) << 32))
    throw InputError("grid", format("{} x {} x {}", g.nx, g.ny, g.nz),
                     "fewer than 2^32 padded points for --device gpu");
}
}  // namespace

// ---------------------------------------------------------------- GpuPoisson

struct GpuPoisson::Impl {
  Grid g;
  PoissonCore core;
  DeviceArray<double> p;
  explicit Impl(const Grid& grid) : g(grid), core(grid), p(grid.cells()) {}
};

GpuPoisson::GpuPoisson(const Grid& g) {
  require_gpu();
  require_32bit_indices(g);
  impl_ = std::make_unique<Impl>(g);
}
GpuPoisson::~GpuPoisson() = default;

void GpuPoisson::solve(std::vector<double>& data) {
  Impl& m = *impl_;
  m.p.upload(data);
  launch(ReorderZ{m.g, m.p.get(), m.core.a()});
  m.core.solve(m.p.get());
  m.p.download(data.data());
}

double GpuPoisson::time_solve(int reps) {
  Impl& m = *impl_;
  cudaEvent_t t0, t1;
  check(cudaEventCreate(&t0), "event");
  check(cudaEventCreate(&t1), "event");
  check(cudaEventRecord(t0), "event");
  for (int r = 0; r < reps; ++r) {
    launch(ReorderZ{m.g, m.p.get(), m.core.a()});
    m.core.solve(m.p.get());
  }
  check(cudaEventRecord(t1), "event");
  check(cudaEventSynchronize(t1), "event");
  float ms = 0;
  check(cudaEventElapsedTime(&ms, t0, t1), "event");
  cudaEventDestroy(t0);
  cudaEventDestroy(t1);
  return 1e-3 * ms / reps;
}

// ---------------------------------------------------------------- GpuDns

struct GpuDns::Impl {
  Grid g;
  FlowParameters flow;
  TimeParameters time_params;
  double rho_d = 0, rho_c = 0, time = 0, dt = 0, kappa = 0.5;
  long long step = 0;
  bool have_previous = false;
  DeviceArray<double> u, v, w, ou, ov, ow, su, sv, sw, p;
  PoissonCore poisson;
  Reducer reducer;
  // Statistics (statistics.hpp): nine moment sums per cross-section cell, R_ww sums per probe.
  DeviceArray<double> moments, corr, probe_sum;
  DeviceArray<int> probes;
  int probe_count = 0, lags = 0;
  long long samples = 0;
  double wall_sum = 0, bulk_sum = 0;

  explicit Impl(const FractionalStep& cpu, const DuctStatistics& stats)
      : g(cpu.grid_),
        flow(cpu.flow_),
        time_params(cpu.time_params_),
        rho_d(cpu.rho_d_),
        rho_c(cpu.rho_c_),
        time(cpu.time_),
        dt(cpu.dt_),
        kappa(cpu.kappa_),
        step(cpu.step_),
        have_previous(cpu.have_previous_),
        u(g.size()),
        v(g.size()),
        w(g.size()),
        ou(g.size()),
        ov(g.size()),
        ow(g.size()),
        su(g.size()),
        sv(g.size()),
        sw(g.size()),
        p(g.cells()),
        poisson(g),
        moments(9 * size_t(g.ny) * g.nz),
        corr(std::max<size_t>(stats.corr_.size(), 1)),
        probe_sum(std::max<size_t>(stats.probe_sum_.size(), 1)),
        probes(std::max<size_t>(2 * stats.probe_cells_.size(), 1)),
        probe_count(int(stats.probe_cells_.size())),
        lags(g.nx / 2 + 1) {
    u.upload(cpu.vel_.u), v.upload(cpu.vel_.v), w.upload(cpu.vel_.w);
    ou.upload(cpu.old_.u), ov.upload(cpu.old_.v), ow.upload(cpu.old_.w);
    p.upload(cpu.poisson_->data());
    const size_t nc = size_t(g.ny) * g.nz;
    std::vector<double> m(9 * nc);
    const std::vector<double>* sums[9] = {&stats.su_,  &stats.sv_,  &stats.sw_,
                                          &stats.suu_, &stats.svv_, &stats.sww_,
                                          &stats.suv_, &stats.suw_, &stats.svw_};
    for (int q = 0; q < 9; ++q) std::copy(sums[q]->begin(), sums[q]->end(), m.begin() + q * nc);
    moments.upload(m);
    if (probe_count > 0) {
      corr.upload(stats.corr_);
      probe_sum.upload(stats.probe_sum_);
      std::vector<int> jk;
      for (const auto& c : stats.probe_cells_) jk.push_back(c[0]), jk.push_back(c[1]);
      probes.upload(jk);
    }
    samples = stats.samples_, wall_sum = stats.wall_sum_, bulk_sum = stats.bulk_sum_;
  }

  Fields now() const { return {u.get(), v.get(), w.get()}; }

  void boundary_conditions() {
    launch(WallNormalZero{g, v.get(), w.get()});
    launch(WallGhosts{g, u.get(), v.get(), w.get()});
    launch(PeriodicX{g, u.get(), v.get(), w.get()});
  }

  // time_integration.cpp project() on u^n's arrays.
  void project() {
    boundary_conditions();
    launch(DivergenceReordered{g, u.get(), v.get(), w.get(), poisson.a()});
    poisson.solve(p.get());
    launch(Correct{g, p.get(), u.get(), v.get(), w.get()});
    boundary_conditions();
  }

  // time_integration.cpp advance(): Δt from the convective bound (the one scalar copied to the
  // host), u*, predictor over u^{n−1}, swap, projection, pressure scaling.
  void advance() {
    rho_c = reducer.run<true>(g.cells(), ConvectiveBoundOp{g, now()});
    if (!std::isfinite(rho_c))
      throw RuntimeFailure(
          format("DNS blow-up (GPU): non-finite velocity at step {}, t = {} s", step, time));
    const OneLegStep st = plan_step(time_params, rho_c, rho_d, have_previous, dt);
    launch(Extrapolate{g.size(), st, u.get(), v.get(), w.get(), ou.get(), ov.get(), ow.get(),
                       su.get(), sv.get(), sw.get()});
    launch(Predictor{g, st, flow.nu, flow.forcing_x, su.get(), sv.get(), sw.get(), u.get(), v.get(),
                     w.get(), ou.get(), ov.get(), ow.get()});
    std::swap(u, ou), std::swap(v, ov), std::swap(w, ow);  // u = u^p, old = u^n
    project();
    launch(Scale{g.cells(), st.a1 / st.h, p.get()});
    check(cudaGetLastError(), "DNS step kernels");
    have_previous = true;
    time += st.h;
    dt = st.h;
    kappa = st.kappa;
    ++step;
  }
};

namespace {

// Nine moment sums of one (j, k) row over x: one warp per row, a fixed shuffle tree.
__global__ void sample_moments(Grid g, Fields f, double* sums) {
  const size_t warp = (size_t(blockIdx.x) * blockDim.x + threadIdx.x) / 32;
  const int lane = int(threadIdx.x % 32);
  const size_t rows = size_t(g.ny) * g.nz;
  if (warp >= rows) return;
  const int j = int(warp % g.ny), k = int(warp / g.ny);
  double a[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (int i = lane; i < g.nx; i += 32) {
    double c[3];
    cell_centred_velocity(g, f.u, f.v, f.w, g.at(i, j, k), c);
    a[0] += c[0], a[1] += c[1], a[2] += c[2];
    a[3] += c[0] * c[0], a[4] += c[1] * c[1], a[5] += c[2] * c[2];
    a[6] += c[0] * c[1], a[7] += c[0] * c[2], a[8] += c[1] * c[2];
  }
#pragma unroll
  for (int q = 0; q < 9; ++q)
    for (int off = 16; off > 0; off /= 2) a[q] += __shfl_down_sync(0xffffffffu, a[q], off);
  if (lane == 0)
#pragma unroll
    for (int q = 0; q < 9; ++q) sums[size_t(q) * rows + warp] += a[q];
}

// R_ww sums of one probe line (one block per probe), in statistics.cpp's order.
__global__ void sample_probes(Grid g, const double* w, const int* probes, int lags, double* corr,
                              double* probe_sum) {
  extern __shared__ double line[];
  const int p = blockIdx.x;
  const int j = probes[2 * p], k = probes[2 * p + 1];
  for (int i = threadIdx.x; i < g.nx; i += blockDim.x) {
    const size_t n = g.at(i, j, k);
    line[i] = 0.5 * (w[n] + w[n + g.stride_k()]);
  }
  __syncthreads();
  if (threadIdx.x == 0) {
    double s = probe_sum[p];
    for (int i = 0; i < g.nx; ++i) s += line[i];
    probe_sum[p] = s;
  }
  for (int d = threadIdx.x; d < lags; d += blockDim.x) {
    double s = 0;
    for (int i = 0; i < g.nx; ++i) s += line[i] * line[(i + d) % g.nx];
    corr[size_t(p) * lags + d] += s;
  }
}

}  // namespace

GpuDns::GpuDns(const FractionalStep& cpu, const DuctStatistics& stats) {
  require_gpu();
  require_32bit_indices(cpu.grid());
  impl_ = std::make_unique<Impl>(cpu, stats);
}
GpuDns::~GpuDns() = default;

void GpuDns::advance() { impl_->advance(); }

void GpuDns::sample_statistics() {
  Impl& m = *impl_;
  const Grid& g = m.g;
  const size_t rows = size_t(g.ny) * g.nz;
  sample_moments<<<blocks_for(rows * 32), kThreads>>>(g, m.now(), m.moments.get());
  if (m.probe_count > 0)
    sample_probes<<<m.probe_count, 128, size_t(g.nx) * sizeof(double)>>>(
        g, m.w.get(), m.probes.get(), m.lags, m.corr.get(), m.probe_sum.get());
  const double area = 2.0 * g.lx * (g.ly + g.lz);
  m.wall_sum += m.flow.nu *
                m.reducer.run<false>(size_t(g.nx) * (g.nz + g.ny), WallShearOp{g, m.u.get()}) /
                area;
  m.bulk_sum += m.reducer.run<false>(g.cells(), BulkOp{g, m.u.get()}) / double(g.cells());
  check(cudaGetLastError(), "statistics kernels");
  ++m.samples;
}

HistoryValues GpuDns::history() {
  Impl& m = *impl_;
  const Grid& g = m.g;
  HistoryValues h;
  h.time = m.time, h.dt = m.dt, h.kappa = m.kappa;
  h.bulk_velocity = m.reducer.run<false>(g.cells(), BulkOp{g, m.u.get()}) / double(g.cells());
  const double area = 2.0 * g.lx * (g.ly + g.lz);
  h.wall_shear = m.flow.nu *
                 m.reducer.run<false>(size_t(g.nx) * (g.nz + g.ny), WallShearOp{g, m.u.get()}) /
                 area;
  h.kinetic_energy = 0.5 * g.cell_volume() * m.reducer.run<false>(g.cells(), EnergyOp{g, m.now()});
  h.max_divergence = m.reducer.run<true>(g.cells(), MaxDivergenceOp{g, m.now()});
  h.max_velocity = m.reducer.run<true>(g.cells(), MaxVelocityOp{g, m.now()});
  return h;
}

void GpuDns::download(FractionalStep& cpu) const {
  const Impl& m = *impl_;
  m.u.download(cpu.vel_.u.data()), m.v.download(cpu.vel_.v.data()), m.w.download(cpu.vel_.w.data());
  m.ou.download(cpu.old_.u.data()), m.ov.download(cpu.old_.v.data()),
      m.ow.download(cpu.old_.w.data());
  m.p.download(cpu.poisson_->data());
  cpu.time_ = m.time, cpu.dt_ = m.dt, cpu.kappa_ = m.kappa, cpu.step_ = m.step;
  cpu.have_previous_ = m.have_previous, cpu.rho_c_ = m.rho_c;
}

void GpuDns::download(DuctStatistics& stats) const {
  const Impl& m = *impl_;
  const size_t nc = size_t(m.g.ny) * m.g.nz;
  std::vector<double> all(9 * nc);
  m.moments.download(all.data());
  std::vector<double>* sums[9] = {&stats.su_,  &stats.sv_,  &stats.sw_,  &stats.suu_, &stats.svv_,
                                  &stats.sww_, &stats.suv_, &stats.suw_, &stats.svw_};
  for (int q = 0; q < 9; ++q) sums[q]->assign(all.begin() + q * nc, all.begin() + (q + 1) * nc);
  if (m.probe_count > 0) {
    m.corr.download(stats.corr_.data());
    m.probe_sum.download(stats.probe_sum_.data());
  }
  stats.samples_ = m.samples, stats.wall_sum_ = m.wall_sum, stats.bulk_sum_ = m.bulk_sum;
}

double GpuDns::time() const { return impl_->time; }
double GpuDns::dt() const { return impl_->dt; }
long long GpuDns::step() const { return impl_->step; }

size_t GpuDns::device_bytes() const {
  const Impl& m = *impl_;
  return 9 * m.u.bytes() + m.p.bytes() + m.poisson.bytes() + m.moments.bytes() + m.corr.bytes();
}

double GpuDns::time_poisson(int reps) {
  Impl& m = *impl_;
  cudaEvent_t t0, t1;
  check(cudaEventCreate(&t0), "event");
  check(cudaEventCreate(&t1), "event");
  // Solves for the current divergence into a scratch copy of the pressure (the state is kept).
  DeviceArray<double> scratch(m.g.cells());
  check(cudaEventRecord(t0), "event");
  for (int r = 0; r < reps; ++r) {
    launch(DivergenceReordered{m.g, m.u.get(), m.v.get(), m.w.get(), m.poisson.a()});
    m.poisson.solve(scratch.get());
  }
  check(cudaEventRecord(t1), "event");
  check(cudaEventSynchronize(t1), "event");
  float ms = 0;
  check(cudaEventElapsedTime(&ms, t0, t1), "event");
  cudaEventDestroy(t0);
  cudaEventDestroy(t1);
  return 1e-3 * ms / reps;
}

}  // namespace pfdem::ch3
