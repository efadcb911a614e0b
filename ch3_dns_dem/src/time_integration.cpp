#include "time_integration.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "operators.hpp"
#include "pfdem/core/checkpoint.hpp"
#include "pfdem/core/errors.hpp"
#include "pfdem/core/log.hpp"

namespace pfdem::ch3 {

namespace {

bool one_leg_stable(double kappa, std::complex<double> mu) {
  const std::complex<double> a = kappa + 0.5;
  const std::complex<double> b = 2.0 * kappa + mu * (1.0 + kappa);
  const std::complex<double> c = kappa - 0.5 + mu * kappa;
  const std::complex<double> s = std::sqrt(b * b - 4.0 * a * c);
  const double z1 = std::abs((b + s) / (2.0 * a)), z2 = std::abs((b - s) / (2.0 * a));
  return std::max(z1, z2) <= 1.0 + 1e-12;
}

// Candidate one-leg parameters searched by choose_step.
constexpr double kKappaMin = 0.5, kKappaMax = 1.0;
constexpr int kKappaCount = 11;

}  // namespace

double one_leg_stable_radius(double kappa, double angle) {
  const std::complex<double> dir = std::polar(1.0, angle);
  double lo = 0.0, hi = 4.0;  // no member of the family is stable beyond |μ| = 4
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (one_leg_stable(kappa, mid * dir) ? lo : hi) = mid;
  }
  return lo;
}

StepChoice choose_step(double rho_c, double rho_d, double safety) {
  const double modulus = std::hypot(rho_c, rho_d);
  if (!(modulus > 0)) return {1e30, 0.5};
  const double angle = std::atan2(rho_c, -rho_d);  // arg of the corner −ρ_D + iρ_C
  StepChoice best{0.0, kKappaMin};
  for (int c = 0; c < kKappaCount; ++c) {
    const double kappa = kKappaMin + (kKappaMax - kKappaMin) * c / (kKappaCount - 1);
    const double dt = safety * one_leg_stable_radius(kappa, angle) / modulus;
    if (dt > best.dt) best = {dt, kappa};
  }
  return best;
}

FractionalStep::FractionalStep(const Grid& g, FlowParameters flow, TimeParameters time,
                               int threads, const std::string& fftw_planner)
    : grid_(g), flow_(flow), time_params_(time), threads_(threads), vel_(g), old_(g), star_(g),
      poisson_(std::make_unique<PoissonSolver>(g, threads, fftw_planner)) {
  rho_d_ = diffusive_bound(g, flow.nu);
}

void FractionalStep::project(Velocity& vel) {
  const Grid& g = grid_;
  apply_boundary_conditions(g, vel, threads_);
  double* p = poisson_->data();
  const double *u = vel.u.data(), *v = vel.v.data(), *w = vel.w.data();
  threads_.for_slabs(0, g.nz, [&](int, int k0, int k1) {
    for (int k = k0; k < k1; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i)
          p[poisson_->index(i, j, k)] = divergence(g, u, v, w, g.at(i, j, k));
  });
  poisson_->solve();
  // u ← u − grad_h p (−Ω⁻¹Mᵀp): x periodic, y and z only on the interior faces.
  threads_.for_slabs(0, g.nz, [&](int, int k0, int k1) {
    for (int k = k0; k < k1; ++k)
      for (int j = 0; j < g.ny; ++j) {
        const double* pc = p + poisson_->index(0, j, k);
        double* ur = vel.u.data() + g.at(0, j, k);
        ur[0] -= (pc[0] - pc[g.nx - 1]) / g.dx;
        for (int i = 1; i < g.nx; ++i) ur[i] -= (pc[i] - pc[i - 1]) / g.dx;
        if (j > 0) {
          const double* ps = p + poisson_->index(0, j - 1, k);
          double* vr = vel.v.data() + g.at(0, j, k);
          for (int i = 0; i < g.nx; ++i) vr[i] -= (pc[i] - ps[i]) / g.dy;
        }
        if (k > 0) {
          const double* pb = p + poisson_->index(0, j, k - 1);
          double* wr = vel.w.data() + g.at(0, j, k);
          for (int i = 0; i < g.nx; ++i) wr[i] -= (pc[i] - pb[i]) / g.dz;
        }
      }
  });
  apply_boundary_conditions(g, vel, threads_);
}

void FractionalStep::start() {
  project(vel_);
  std::fill(poisson_->data(), poisson_->data() + grid_.cells(), 0.0);
  old_ = vel_;
  have_previous_ = false;
}

OneLegStep plan_step(const TimeParameters& p, double rho_c, double rho_d, bool have_previous,
                     double dt_prev) {
  // Step size and one-leg parameter (first step: forward Euler, stable radius −2cos(arg λ)).
  double h, kappa;
  if (p.dt_fixed > 0) {
    h = p.dt_fixed;
    kappa = 0.5;
  } else {
    const StepChoice c = choose_step(rho_c, rho_d, p.safety);
    h = std::min(c.dt, p.dt_max);
    kappa = c.kappa;
    if (!have_previous) {
      // Forward Euler is unstable on the imaginary axis, but one step at half the one-leg step
      // (|μ| ≲ 0.4) amplifies by at most √(1 + |μ|²) ≈ 1.08; the step then grows gradually.
      h *= 0.5;
    } else {
      h = std::min(h, p.max_growth * dt_prev);
    }
  }
  if (!have_previous) kappa = 0.5;
  OneLegStep s;
  s.h = h;
  s.kappa = kappa;
  const double phi = have_previous ? h / dt_prev : 1.0;
  const double r = 1.0 / phi;
  s.am1 = (2.0 * kappa - 1.0) / (r * (1.0 + r));
  s.a1 = 1.0 + (2.0 * kappa - 1.0) / (1.0 + r);
  s.a0 = -s.a1 - s.am1;
  s.beta = kappa * phi;
  return s;
}

void FractionalStep::advance() {
  const Grid& g = grid_;
  rho_c_ = convective_bound(g, vel_, threads_);
  if (!std::isfinite(rho_c_))
    throw RuntimeFailure(format("DNS blow-up: non-finite velocity at step {}, t = {} s", step_,
                                time_));
  const OneLegStep st = plan_step(time_params_, rho_c_, rho_d_, have_previous_, dt_);
  const double h = st.h;

  // u* on the whole padded array: the halo rules are linear, so extrapolating the halos is the
  // same as filling them from the extrapolated interior.
  threads_.for_slabs(0, g.sz(), [&](int, int k0, int k1) {
    const size_t b = size_t(k0) * g.stride_k(), e = size_t(k1) * g.stride_k();
    for (size_t n = b; n < e; ++n) {
      star_.u[n] = one_leg_extrapolate(st, vel_.u[n], old_.u[n]);
      star_.v[n] = one_leg_extrapolate(st, vel_.v[n], old_.v[n]);
      star_.w[n] = one_leg_extrapolate(st, vel_.w[n], old_.w[n]);
    }
  });

  // Predictor, written over u^{n−1}: u^p = (−a₀u^n − a₋₁u^{n−1} + h(R(u*) + f)) / a₁.
  const double *su = star_.u.data(), *sv = star_.v.data(), *sw = star_.w.data();
  const double nu = flow_.nu, fx = flow_.forcing_x;
  threads_.for_slabs(0, g.nz, [&](int, int k0, int k1) {
    for (int k = k0; k < k1; ++k)
      for (int j = 0; j < g.ny; ++j) {
        const size_t row = g.at(0, j, k);
        for (int i = 0; i < g.nx; ++i) {
          const size_t n = row + size_t(i);
          const double ru = -convection_u(g, su, sv, sw, n) + nu * laplacian(g, su, n) + fx;
          old_.u[n] = one_leg_predict(st, vel_.u[n], old_.u[n], ru);
        }
        if (j > 0)
          for (int i = 0; i < g.nx; ++i) {
            const size_t n = row + size_t(i);
            const double rv = -convection_v(g, su, sv, sw, n) + nu * laplacian(g, sv, n);
            old_.v[n] = one_leg_predict(st, vel_.v[n], old_.v[n], rv);
          }
        if (k > 0)
          for (int i = 0; i < g.nx; ++i) {
            const size_t n = row + size_t(i);
            const double rw = -convection_w(g, su, sv, sw, n) + nu * laplacian(g, sw, n);
            old_.w[n] = one_leg_predict(st, vel_.w[n], old_.w[n], rw);
          }
      }
  });
  std::swap(vel_, old_);  // vel_ = u^p, old_ = u^n
  project(vel_);
  // The projection potential times a₁/h is the kinematic pressure p^{n+1}.
  double* p = poisson_->data();
  const double scale = st.a1 / h;
  for (size_t c = 0; c < g.cells(); ++c) p[c] *= scale;

  have_previous_ = true;
  time_ += h;
  dt_ = h;
  kappa_ = st.kappa;
  ++step_;
}

void FractionalStep::save(CheckpointWriter& out) const {
  out.put<int>(grid_.nx);
  out.put<int>(grid_.ny);
  out.put<int>(grid_.nz);
  out.put(time_);
  out.put(dt_);
  out.put(kappa_);
  out.put(step_);
  out.put<int>(have_previous_ ? 1 : 0);
  for (const Field* f : {&vel_.u, &vel_.v, &vel_.w, &old_.u, &old_.v, &old_.w}) out.put_vector(*f);
  out.put_vector(std::vector<double>(poisson_->data(), poisson_->data() + grid_.cells()));
}

void FractionalStep::load(CheckpointReader& in) {
  const int nx = in.get<int>(), ny = in.get<int>(), nz = in.get<int>();
  if (nx != grid_.nx || ny != grid_.ny || nz != grid_.nz)
    throw InputError("--restart", in.file().string(),
                     format("a checkpoint of a {} x {} x {} grid (it holds {} x {} x {})", grid_.nx,
                            grid_.ny, grid_.nz, nx, ny, nz));
  time_ = in.get<double>();
  dt_ = in.get<double>();
  kappa_ = in.get<double>();
  step_ = in.get<long long>();
  have_previous_ = in.get<int>() != 0;
  for (Field* f : {&vel_.u, &vel_.v, &vel_.w, &old_.u, &old_.v, &old_.w}) {
    *f = in.get_vector<double>();
    if (f->size() != grid_.size()) throw InputError("--restart", in.file().string(), "a matching field size");
  }
  const auto p = in.get_vector<double>();
  if (p.size() != grid_.cells()) throw InputError("--restart", in.file().string(), "a matching pressure size");
  std::copy(p.begin(), p.end(), poisson_->data());
}

}  // namespace pfdem::ch3
