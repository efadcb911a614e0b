// Time integration of Eq. 3.2 (thesis §3.1.1, §3.1.3): explicit second-order one-leg scheme
// (Verstappen & Veldman 2003) for convection and diffusion, fractional-step projection (Eq. 3.3)
// and a self-adaptive Δt in the spirit of Trias & Lehmkuhl (Numer. Heat Transfer B 60, 2011).
//
// One-leg scheme with variable steps h = Δt_n, h' = Δt_{n−1}, φ = h/h', r = 1/φ:
//   a₁ u^{n+1} + a₀ u^n + a₋₁ u^{n−1} = h [ R(u*) + f − grad_h p^{n+1} ],
//   u* = (1 + κφ) u^n − κφ u^{n−1}          (u extrapolated to t* = t^n + κh),
//   a₋₁ = (2κ − 1)/(r(1 + r)),  a₁ = 1 + (2κ − 1)/(1 + r),  a₀ = −a₁ − a₋₁,
// with R(u) = −Ω⁻¹(C(u) + D)u. These coefficients make the left side equal h du/dt(t*) + O(h³)
// for any φ (Taylor expansion about t^n); for φ = 1 they are the constant-step scheme
// (κ+½, −2κ, κ−½). κ = ½ is the Adams–Bashforth-like member.
//
// Adaptive step: the eigenvalues of Ω⁻¹(C + D) lie in the box |Im λ| ≤ ρ_C, −ρ_D ≤ Re λ ≤ 0
// (Bendixson; ρ_C, ρ_D from Gershgorin bounds in operators.hpp). As in Trias & Lehmkuhl, the step
// is set by the corner eigenvalue λ = −ρ_D + iρ_C: for each κ ∈ [½, 1] the largest stable
// |hλ| along arg λ is found from the roots of the characteristic polynomial
//   (κ+½) z² − (2κ + μ(1+κ)) z + (κ − ½ + μκ) = 0,  μ = hλ,
// and the (κ, h) giving the largest step is taken, times a safety factor. Note: purely imaginary
// μ are (weakly) unstable for every κ; such eigenvalues come with viscous damping in practice.
// The very first step has no u^{n−1} and is a forward-Euler step (κ = ½, u^{n−1} = u^n).
#pragma once

#include <memory>
#include <string>

#include "fields.hpp"
#include "pfdem/core/host_device.hpp"
#include "poisson.hpp"

namespace pfdem {
class CheckpointWriter;
class CheckpointReader;
}  // namespace pfdem

namespace pfdem::ch3 {

// Largest |μ| such that μ = |μ| e^{i angle} is stable for the one-leg scheme with parameter κ.
double one_leg_stable_radius(double kappa, double angle);

struct StepChoice {
  double dt;     // [s]
  double kappa;  // one-leg parameter
};
// Stable (Δt, κ) for the spectral bounds ρ_C, ρ_D [1/s], times `safety`.
StepChoice choose_step(double rho_c, double rho_d, double safety);

struct TimeParameters;

// One step of the one-leg scheme: Δt, κ and the variable-step coefficients of the header comment.
struct OneLegStep {
  double h = 0, kappa = 0.5;
  double a1 = 1, a0 = -1, am1 = 0;  // a₁, a₀, a₋₁
  double beta = 0;                  // κφ: u* = (1 + β)uⁿ − βuⁿ⁻¹
};
// The step after one of length dt_prev (have_previous) or the first step (forward Euler), from
// the spectral bounds; shared by the CPU and GPU solvers.
OneLegStep plan_step(const TimeParameters& p, double rho_c, double rho_d, bool have_previous,
                     double dt_prev);

// u* = (1 + β)uⁿ − βuⁿ⁻¹ (u extrapolated to t* = tⁿ + κh).
PFDEM_HD double one_leg_extrapolate(const OneLegStep& s, double un, double uold) {
  return (1.0 + s.beta) * un - s.beta * uold;
}
// Predictor u^p = (−a₀uⁿ − a₋₁uⁿ⁻¹ + h·rhs)/a₁ with rhs = R(u*) + f.
PFDEM_HD double one_leg_predict(const OneLegStep& s, double un, double uold, double rhs) {
  return (-s.a0 * un - s.am1 * uold + s.h * rhs) / s.a1;
}

struct FlowParameters {
  double nu = 0;         // kinematic viscosity [m²/s]
  double forcing_x = 0;  // −(1/ρ) dp/dx of the mean pressure gradient [m/s²]
};

struct TimeParameters {
  double safety = 0.8;     // fraction of the stable step
  double dt_max = 1e30;    // [s]
  double dt_fixed = 0.0;   // > 0: constant step (tests); 0: self-adaptive
  double max_growth = 1.1; // Δt_n ≤ max_growth · Δt_{n−1}
};

// The DNS state (u^n, u^{n−1}, p) and one fractional step.
class FractionalStep {
 public:
  FractionalStep(const Grid& g, FlowParameters flow, TimeParameters time, int threads,
                 const std::string& fftw_planner = "estimate");

  const Grid& grid() const { return grid_; }
  const Threads& threads() const { return threads_; }
  const FlowParameters& flow() const { return flow_; }
  // u^n; after changing it call set_initial_velocity's projection via start().
  Velocity& velocity() { return vel_; }
  const Velocity& velocity() const { return vel_; }
  // Projects the current velocity (which becomes u^0) and forgets u^{n−1}.
  void start();
  // Advances one step with the adaptive (or fixed) Δt.
  void advance();
  // Makes vel discretely solenoidal: solves L p = M u (Eq. 3.3) and corrects u ← u − grad_h p.
  void project(Velocity& vel);
  // Kinematic pressure p^{n} [m²/s²] (periodic part; the mean gradient is −forcing_x) on the
  // cells, contiguous i + nx(j + ny k).
  const double* pressure() const { return poisson_->data(); }

  double time() const { return time_; }
  double dt() const { return dt_; }
  double kappa() const { return kappa_; }
  long long step() const { return step_; }
  double rho_convective() const { return rho_c_; }
  double rho_diffusive() const { return rho_d_; }

  void save(CheckpointWriter& out) const;
  void load(CheckpointReader& in);

 private:
  friend class GpuDns;  // gpu/gpu_dns.hpp uploads and downloads this state
  Grid grid_;
  FlowParameters flow_;
  TimeParameters time_params_;
  Threads threads_;
  Velocity vel_, old_, star_;
  std::unique_ptr<PoissonSolver> poisson_;
  double time_ = 0, dt_ = 0, kappa_ = 0.5, rho_c_ = 0, rho_d_ = 0;
  long long step_ = 0;
  bool have_previous_ = false;
};

}  // namespace pfdem::ch3
