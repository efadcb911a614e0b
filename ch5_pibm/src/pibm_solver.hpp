// The LBM-PIBM-DEM solver of thesis chapter 5, in 2D (D2Q9) and 3D (D3Q15). One fluid step:
//   1. interpolate():       for every PIBM particle, the populations at its centre X (Lagrange,
//                           Eq. 5.4-5.5) and the momentum-exchange force density g(X) of Eq. 5.6-
//                           5.7 for a particle at rest, g0, plus the interpolated density ρ_X;
//   2. advance_particles(): N DEM sub-steps (Hertz-Mindlin, Eq. 2.8-2.12) in which each particle
//                           feels F = −A_p g(U_p) (Eq. 5.12) with its current velocity U_p;
//   3. spread():            the time average of that force over the step, with the opposite
//                           sign, spread onto the lattice by the cosine delta (Eq. 5.9-5.11);
//                           full-IBM obstacle spheres (hybrid, Fig. 5.15) add theirs by
//                           ibm::apply_momentum_exchange;
//   4. stream_and_collide(): BGK + Guo forcing (Eq. 5.2-5.3, 5.8).
// Each particle is one Lagrangian point with weight A_p = π d²/4 (3D, Eq. 5.9) or d per unit
// depth (2D, ibm::add_particle); it has no hydrodynamic torque (§5.1.2).
//
// Why the PIBM force is integrated inside the DEM sub-steps. g is linear in U_p: Eq. 5.6-5.7 give
// g(U) = g0 + 2 ρ_X U (lattice units), so F = −A_p g0 − C U with C = 2 ρ_X A_p, a linear drag
// towards the velocity the fluid imposes. Its relaxation time m/C is, in lattice steps,
// (ρ_p/ρ_f) d_lu/3 in 3D: 0.08-0.34 Δt_LBM for the four sizes of Table 5.2. Frozen over the
// step (explicit, as the IBM force of ch4) the particle velocity would oscillate and grow
// (|1 − Δt C/m| > 1). We therefore give the DEM the drag through its global damping (Eq. 2.8,
// rate C0/m with C0 = 2 A_p, i.e. ρ = 1), which the central-difference update treats
// Crank-Nicolson-like and is stable for any step, and put −A_p g0 − (C − C0) U (explicit, tiny:
// ρ_X − 1 ~ 1e-4) into the external force. The global damping needs one rate for all moving
// particles: they must share diameter and density (checked). The damping would also slow the
// rotation, which PIBM does not do (no torque); the undamped angular velocity is restored after
// each sub-step (exact: ω_undamped = (1 + c) ω_new + c ω_old, c = rate Δt/2).
// The force the fluid receives in step 3 is minus the particles' force averaged over the
// sub-steps, so momentum is exchanged exactly: Σ F(fluid) = −Σ F(particles) every step.
//
// Near a wall (pibm.wall_spreading): common/ibm's delta drops the nodes beyond the wall and
// rescales the others, which concentrates a near-wall point's force on fewer nodes and lets it
// drag more fluid along, so particles next to a wall settle faster than in the bulk: the
// opposite of wall hindrance. With "absorb" (default) the kept nodes keep their plain weights
// and the wall takes the rest (ibm::spreading_stencils); "renormalize" is the other choice.
//
// Buoyancy: the lattice fluid has no hydrostatic pressure, so −m_f g is added to each particle.
//
// Density enlargement (thesis §4.2, DESIGN §5.1): the DEM moves the particles with mass λm and
// receives λ × every non-contact force, so hydrodynamic force, drag rate and gravity give the
// true accelerations; only the contacts see λ× the inertia (a λ× softer material), Δt_R ∝ √λ.
// Fixed bodies (PIBM cube points, IBM spheres) are DEM particles reset to their place after every
// sub-step, so moving particles collide with them.
#pragma once

#include <memory>
#include <vector>

#include "pibm_case.hpp"
#include "pfdem/core/checkpoint.hpp"
#include "pfdem/core/parallel.hpp"
#include "pfdem/core/timer.hpp"
#include "pfdem/core/units.hpp"
#include "pfdem/dem/system.hpp"
#include "pfdem/ibm/lagrangian_points.hpp"
#include "pfdem/lbm/fluid.hpp"

namespace pfdem::ch5 {

template <class L>
class PibmSolver {
 public:
  static constexpr int dim = L::dim;
  using Fluid = lbm::Fluid<L>;
  using V = Vec<dim>;

  PibmSolver(const PibmCase& c, int threads);

  // One fluid step Δt_LBM: the four steps above in order.
  void step();
  void interpolate();
  void advance_particles();
  void spread();
  void stream_and_collide();

  double time_s() const { return double(steps_) * case_.dt_s; }
  long long steps() const { return steps_; }
  const PibmCase& setup() const { return case_; }
  const Fluid& fluid() const { return *fluid_; }
  const dem::DemSystem<dim>& dem() const { return dem_; }
  const units::LatticeScale& scale() const { return scale_; }
  int substeps() const { return substeps_; }
  double dem_time_step_s() const { return dem_.settings.time_step_s; }
  double drag_rate_1_s() const { return drag_rate_; }
  size_t ibm_points() const { return ibm_points_.size(); }
  BodyKind kind(size_t i) const { return case_.bodies[i].kind; }

  // Per body, SI: the hydrodynamic force of the last step (PIBM: mean over the sub-steps of
  // Eq. 5.12; IBM spheres: Eq. 4.14), true mass.
  const std::vector<V>& fluid_force_n() const { return fluid_force_; }
  double mass_kg(size_t i) const { return mass_[i]; }
  // Momentum balance of the last step (SI, N; N per metre of depth in 2D): the force spread on
  // the lattice plus the part left to the walls (pibm.wall_spreading = "absorb"), and the force
  // on all bodies; they cancel to round-off.
  V force_on_fluid_n() const { return force_on_fluid_; }
  V force_on_bodies_n() const { return force_on_bodies_; }
  double max_overlap_ratio() const { return max_overlap_; }
  // Wall seconds in "lbm", "pibm" (interpolation, force, spreading), "ibm" (obstacle spheres),
  // "dem" (contacts and motion).
  const SectionTimers& timers() const { return timers_; }

  void save(CheckpointWriter& out) const;
  void load(CheckpointReader& in);

 private:
  V lattice_position(size_t i) const;

  PibmCase case_;
  units::LatticeScale scale_;
  std::unique_ptr<Fluid> fluid_;
  ThreadPool dem_pool_, pibm_pool_;
  dem::DemSystem<dim> dem_;
  int substeps_ = 1;
  long long steps_ = 0;
  double force_unit_n_ = 0;     // SI newtons per lattice force unit (lbm/force_units.hpp)
  double drag_rate_ = 0;        // C0/m of the moving particles (1/s)
  std::vector<size_t> pibm_;    // bodies coupled by one point (moving and fixed)
  std::vector<double> weight_lu_;  // A_p (3D) or d (2D), lattice units, per body
  std::vector<double> mass_, fluid_mass_;
  std::vector<V> rest_force_n_;    // −A_p g0 − (C − C0) U at the start of the step (SI)
  std::vector<V> fluid_force_;     // mean hydrodynamic force of the step (SI)
  std::vector<V> start_lu_;        // lattice position at the start of the step (interpolation)
  std::vector<Vec<dim>> home_;     // fixed bodies' positions
  // Full-IBM obstacle spheres.
  ibm::LagrangianPoints<dim> ibm_points_;
  std::vector<ibm::RigidBody<dim>> ibm_bodies_;
  std::vector<size_t> ibm_body_index_;  // body index of each IBM sphere
  V force_on_fluid_ = V::Zero(), force_on_bodies_ = V::Zero(), to_walls_ = V::Zero();
  double max_overlap_ = 0;
  SectionTimers timers_;
};

}  // namespace pfdem::ch5
