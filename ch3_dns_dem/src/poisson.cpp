#include "poisson.hpp"

#include <fftw3.h>

#include <cmath>
#include <mutex>

#include "dct.hpp"
#include "pfdem/core/errors.hpp"

namespace pfdem::ch3 {

namespace {

// FFTW's planner is global state: initialise the threads once and plan under a lock.
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

void init_fftw_threads() {
  static const bool ok = fftw_init_threads() != 0;
  if (!ok) throw RuntimeFailure("FFTW: fftw_init_threads failed");
}

std::vector<double> eigenvalues(int n, double h, bool periodic) {
  std::vector<double> e(static_cast<size_t>(n));
  for (int m = 0; m < n; ++m) e[size_t(m)] = second_difference_eigenvalue(m, n, h, periodic);
  return e;
}

}  // namespace

PoissonSolver::PoissonSolver(const Grid& g, int threads, const std::string& planner)
    : nx_(g.nx), ny_(g.ny), nz_(g.nz),
      eig_x_(eigenvalues(g.nx, g.dx, true)),
      eig_y_(eigenvalues(g.ny, g.dy, false)),
      eig_z_(eigenvalues(g.nz, g.dz, false)) {
  std::lock_guard<std::mutex> lock(planner_mutex());
  init_fftw_threads();
  fftw_plan_with_nthreads(threads);
  data_ = fftw_alloc_real(g.cells());
  if (!data_) throw RuntimeFailure("FFTW: cannot allocate the Poisson buffer");
  const unsigned flags = planner == "measure" ? FFTW_MEASURE : FFTW_ESTIMATE;
  // FFTW's dimensions are row-major (last = fastest): {z, y, x}.
  const int n[3] = {nz_, ny_, nx_};
  const fftw_r2r_kind fwd[3] = {FFTW_REDFT10, FFTW_REDFT10, FFTW_R2HC};
  const fftw_r2r_kind bwd[3] = {FFTW_REDFT01, FFTW_REDFT01, FFTW_HC2R};
  forward_ = fftw_plan_r2r(3, n, data_, data_, fwd, flags);
  backward_ = fftw_plan_r2r(3, n, data_, data_, bwd, flags);
  if (!forward_ || !backward_) throw RuntimeFailure("FFTW: planning the Poisson transforms failed");
  // MEASURE overwrites the buffer while planning.
  for (size_t c = 0; c < g.cells(); ++c) data_[c] = 0.0;
}

PoissonSolver::~PoissonSolver() {
  std::lock_guard<std::mutex> lock(planner_mutex());
  if (forward_) fftw_destroy_plan(static_cast<fftw_plan>(forward_));
  if (backward_) fftw_destroy_plan(static_cast<fftw_plan>(backward_));
  fftw_free(data_);
}

void PoissonSolver::solve() {
  fftw_execute(static_cast<fftw_plan>(forward_));
  // Unnormalised transforms: forward then backward multiplies by nx · 2ny · 2nz.
  const double norm = 1.0 / (double(nx_) * 2.0 * ny_ * 2.0 * nz_);
  for (int k = 0; k < nz_; ++k)
    for (int j = 0; j < ny_; ++j) {
      const double eyz = eig_y_[size_t(j)] + eig_z_[size_t(k)];
      double* row = data_ + index(0, j, k);
      for (int i = 0; i < nx_; ++i) {
        const double lambda = eig_x_[size_t(i)] + eyz;
        row[i] = lambda < 0.0 ? row[i] * norm / lambda : 0.0;  // λ = 0 only for the mean
      }
    }
  fftw_execute(static_cast<fftw_plan>(backward_));
}

}  // namespace pfdem::ch3
