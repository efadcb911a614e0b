// The GPU solver's passes (step_passes.hpp, poisson_passes.hpp) replayed on the CPU: each pass
// runs over the same index range as its CUDA kernel, FFTW's strided real transforms stand in for
// cuFFT's (same lengths, strides and batches), and the step follows GpuDns::Impl::advance() in
// gpu/gpu_dns.cu. The tests compare it with the CPU solver, so the GPU code's index algebra and
// pass order are checked where no GPU is present.
#pragma once

#include <fftw3.h>

#include <stdexcept>
#include <utility>
#include <vector>

#include "dct.hpp"
#include "operators.hpp"
#include "poisson_passes.hpp"
#include "step_passes.hpp"
#include "time_integration.hpp"

namespace pfdem::ch3::test {

template <typename Pass>
void replay(const Pass& pass) {
  for (size_t c = 0; c < pass.count(); ++c) pass(c);
}

// A batch of 1-D real transforms of length n, as cuFFT's plans in gpu_dns.cu.
inline void real_fft(bool forward, int n, int stride, int batch, int dist_real, int dist_complex,
                     double* real, Complex* cplx) {
  fftw_complex* c = reinterpret_cast<fftw_complex*>(cplx);
  fftw_plan plan = forward
                       ? fftw_plan_many_dft_r2c(1, &n, batch, real, nullptr, stride, dist_real, c,
                                                nullptr, stride, dist_complex, FFTW_ESTIMATE)
                       : fftw_plan_many_dft_c2r(1, &n, batch, c, nullptr, stride, dist_complex,
                                                real, nullptr, stride, dist_real, FFTW_ESTIMATE);
  if (!plan) throw std::runtime_error("FFTW plan failed");
  fftw_execute(plan);
  fftw_destroy_plan(plan);
}

// PoissonCore::solve() of gpu_dns.cu: right-hand side z-reordered in a (layout A), solution in p.
class ReplayPoisson {
 public:
  explicit ReplayPoisson(const Grid& g)
      : g_(g),
        b_(g.cells()),
        cc_(g.cells()),
        c1_(size_t(g.nx) * g.ny * (g.nz / 2 + 1)),
        c2_(size_t(g.nx) * g.nz * (g.ny / 2 + 1)),
        c3_(size_t(g.nx / 2 + 1) * g.ny * g.nz),
        cz_(size_t(g.nz)),
        sz_(size_t(g.nz)),
        cy_(size_t(g.ny)),
        sy_(size_t(g.ny)),
        ex_(size_t(g.nx / 2 + 1)),
        ey_(size_t(g.ny)),
        ez_(size_t(g.nz)) {
    for (int k = 0; k < g.nz; ++k) makhoul_twiddle(k, g.nz, cz_[size_t(k)], sz_[size_t(k)]);
    for (int k = 0; k < g.ny; ++k) makhoul_twiddle(k, g.ny, cy_[size_t(k)], sy_[size_t(k)]);
    for (int m = 0; m <= g.nx / 2; ++m)
      ex_[size_t(m)] = second_difference_eigenvalue(m, g.nx, g.dx, true);
    for (int m = 0; m < g.ny; ++m)
      ey_[size_t(m)] = second_difference_eigenvalue(m, g.ny, g.dy, false);
    for (int m = 0; m < g.nz; ++m)
      ez_[size_t(m)] = second_difference_eigenvalue(m, g.nz, g.dz, false);
  }

  void solve(double* a, double* p) {
    const int nx = g_.nx, ny = g_.ny, nz = g_.nz;
    const Twiddles tz{cz_.data(), sz_.data()}, ty{cy_.data(), sy_.data()};
    const double norm = 1.0 / (double(nx) * 2.0 * ny * 2.0 * nz);
    real_fft(true, nz, nx * ny, nx * ny, 1, 1, a, c1_.data());
    replay(Dct2ZFinish{g_, tz, c1_.data(), b_.data()});
    real_fft(true, ny, nx * nz, nx * nz, 1, 1, b_.data(), c2_.data());
    replay(Dct2YFinish{g_, ty, c2_.data(), cc_.data()});
    real_fft(true, nx, 1, ny * nz, nx, nx / 2 + 1, cc_.data(), c3_.data());
    replay(Divide{g_, {ex_.data(), ey_.data(), ez_.data()}, norm, c3_.data()});
    real_fft(false, nx, 1, ny * nz, nx, nx / 2 + 1, cc_.data(), c3_.data());
    replay(Dct3YPrepare{g_, ty, cc_.data(), c2_.data()});
    real_fft(false, ny, nx * nz, nx * nz, 1, 1, b_.data(), c2_.data());
    replay(Dct3ZPrepare{g_, tz, b_.data(), c1_.data()});
    real_fft(false, nz, nx * ny, nx * ny, 1, 1, a, c1_.data());
    replay(Dct3ZFinish{g_, a, p});
  }

 private:
  Grid g_;
  std::vector<double> b_, cc_;
  std::vector<Complex> c1_, c2_, c3_;
  std::vector<double> cz_, sz_, cy_, sy_, ex_, ey_, ez_;
};

// GpuDns::Impl::advance() with host arrays, from a FractionalStep right after start().
class ReplayStep {
 public:
  explicit ReplayStep(const FractionalStep& cpu)
      : g_(cpu.grid()),
        flow_(cpu.flow()),
        vel_(cpu.velocity()),
        old_(cpu.velocity()),
        star_(g_),
        p_(g_.cells(), 0.0),
        a_(g_.cells(), 0.0),
        poisson_(g_),
        rho_d_(diffusive_bound(g_, flow_.nu)) {}

  void advance() {
    const double rho_c = convective_bound(g_, vel_, Threads(1));
    const OneLegStep st = plan_step(time_, rho_c, rho_d_, have_previous_, dt_);
    replay(Extrapolate{g_.size(), st, vel_.u.data(), vel_.v.data(), vel_.w.data(), old_.u.data(),
                       old_.v.data(), old_.w.data(), star_.u.data(), star_.v.data(),
                       star_.w.data()});
    replay(Predictor{g_, st, flow_.nu, flow_.forcing_x, star_.u.data(), star_.v.data(),
                     star_.w.data(), vel_.u.data(), vel_.v.data(), vel_.w.data(), old_.u.data(),
                     old_.v.data(), old_.w.data()});
    std::swap(vel_, old_);
    boundary_conditions();
    replay(DivergenceReordered{g_, vel_.u.data(), vel_.v.data(), vel_.w.data(), a_.data()});
    poisson_.solve(a_.data(), p_.data());
    replay(Correct{g_, p_.data(), vel_.u.data(), vel_.v.data(), vel_.w.data()});
    boundary_conditions();
    replay(Scale{g_.cells(), st.a1 / st.h, p_.data()});
    have_previous_ = true;
    t_ += st.h;
    dt_ = st.h;
  }
  const Velocity& velocity() const { return vel_; }
  const std::vector<double>& pressure() const { return p_; }
  double time() const { return t_; }

 private:
  void boundary_conditions() {
    replay(WallNormalZero{g_, vel_.v.data(), vel_.w.data()});
    replay(WallGhosts{g_, vel_.u.data(), vel_.v.data(), vel_.w.data()});
    replay(PeriodicX{g_, vel_.u.data(), vel_.v.data(), vel_.w.data()});
  }

  Grid g_;
  FlowParameters flow_;
  TimeParameters time_;
  Velocity vel_, old_, star_;
  std::vector<double> p_, a_;
  ReplayPoisson poisson_;
  double rho_d_, t_ = 0, dt_ = 0;
  bool have_previous_ = false;
};

}  // namespace pfdem::ch3::test
