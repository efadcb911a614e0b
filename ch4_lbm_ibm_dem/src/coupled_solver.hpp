// The coupled LBM-IBM-DEM solver of thesis §4.2 (flow chart Fig. 4.2). One fluid step:
//   1. place_markers():       Lagrangian points from the discs' DEM state (position, U_p + Ω_p × r);
//   2. exchange_momentum():   f at the points (Eq. 4.6), momentum exchange (Eq. 4.7-4.8), spread
//                             onto the lattice (Eq. 4.10-4.12), body force/torque (Eq. 4.13-4.15);
//   3. stream_and_collide():  BGK + Guo forcing (Eq. 4.2-4.5, 4.9) with the spread force;
//   4. advance_particles():   N DEM sub-steps (Eq. 2.8-2.12, Hertz-Mindlin) with the fluid force
//                             frozen (Owen et al.; §4.2), optionally with the thesis's density
//                             enlargement of the contact inertia.
//
// Force on a disc (2D force per unit depth × the disc depth `depth`, DESIGN §5.1):
//   m_p dU/dt = F_IBM + dP_in/dt + (m_p − m_f) g + F_contact (+ F_LJ),
// F_IBM the momentum-exchange load (Eq. 4.14), m_f = ρ_f V the displaced fluid (the lattice has
// no hydrostatic pressure, so buoyancy is added explicitly) and P_in the momentum of the lattice
// fluid inside the disc. The IBM load includes the force that accelerates that inside fluid;
// dP_in/dt gives it back (Kempe & Fröhlich 2012, J. Comput. Phys. 231:3663, who show this keeps
// density ratios near 1 stable — the DKT's is 1.01). The thesis does not say how it handles the
// inside fluid; `ibm.internal_fluid = "none"` drops the term (the disc then carries the inside
// fluid's inertia as extra mass during accelerations; terminal velocities are unaffected).
// P_in = Σ α ρ u over the nodes, α = clamp(R − s + 1/2, 0, 1) the linear fraction of a node at
// distance s from the centre covered by the disc; likewise the angular momentum for the torque.
//
// Density enlargement (thesis §4.2, Sheng et al.): the DEM integrates the discs with mass λm and
// inertia λI, and receives λ × (every non-contact force), so those forces give the true
// accelerations while the contact forces act on λ× the inertia — the contact dynamics of a
// material λ× softer, with Δt_R ∝ √λ. The maximum overlap reached is reported.
//
// DemSystem has no external torque, so the frozen fluid torque is applied as an angular-
// velocity increment Δω = Δt T/I after each DEM sub-step; with β = 0 the central-difference
// update ω ← ω + Δt ΣT/I is linear in T, so this equals adding T to the torque sum.
#pragma once

#include <memory>
#include <vector>

#include "coupled_case.hpp"
#include "lennard_jones.hpp"
#include "pfdem/core/checkpoint.hpp"
#include "pfdem/core/parallel.hpp"
#include "pfdem/core/timer.hpp"
#include "pfdem/dem/system.hpp"
#include "pfdem/ibm/lagrangian_points.hpp"
#include "pfdem/lbm/d2q9.hpp"
#include "pfdem/lbm/fluid.hpp"

namespace pfdem::ch4 {

class CoupledSolver {
 public:
  using Fluid = lbm::Fluid<lbm::D2Q9>;

  CoupledSolver(const CoupledCase& c, int threads);

  // One fluid step Δt_LBM: the four steps above in order.
  void step();
  void place_markers();
  void exchange_momentum();
  void stream_and_collide();
  void advance_particles();

  double time_s() const { return double(steps_) * case_.dt_s; }
  long long steps() const { return steps_; }
  const CoupledCase& setup() const { return case_; }
  const Fluid& fluid() const { return *fluid_; }
  const dem::DemSystem<2>& dem() const { return dem_; }
  const units::LatticeScale& scale() const { return scale_; }
  int substeps() const { return substeps_; }
  double dem_time_step_s() const { return dem_.settings.time_step_s; }
  size_t markers() const { return points_.size(); }

  // Per disc, SI: the fluid force F_IBM + dP_in/dt (N) and torque (N m) of the last step, the
  // true mass and the disc depth.
  const std::vector<Vec2>& fluid_force_n() const { return fluid_force_; }
  const std::vector<double>& fluid_torque_n_m() const { return fluid_torque_; }
  double mass_kg(size_t i) const { return mass_[i]; }
  double depth_m(size_t i) const { return depth_[i]; }
  // Largest overlap / radius since the start (DESIGN §5.1 check).
  double max_overlap_ratio() const { return max_overlap_; }
  // Wall seconds in "lbm", "ibm" (markers, exchange, inside-fluid momentum) and "dem".
  const SectionTimers& timers() const { return timers_; }

  void save(CheckpointWriter& out) const;
  void load(CheckpointReader& in);

 private:
  void inside_momentum(std::vector<Vec2>& momentum, std::vector<double>& angular);
  void add_repulsion(std::vector<Vec2>& force) const;

  CoupledCase case_;
  units::LatticeScale scale_;
  std::unique_ptr<Fluid> fluid_;
  ThreadPool serial_pool_{1};
  ThreadPool* dem_pool_ = &serial_pool_;  // the fluid's threads when there are many discs
  ThreadPool* ibm_pool_ = &serial_pool_;
  dem::DemSystem<2> dem_;
  ibm::LagrangianPoints<2> points_;
  std::vector<ibm::RigidBody<2>> bodies_;
  LennardJonesRepulsion repulsion_;
  int substeps_ = 1;
  long long steps_ = 0;
  std::vector<double> mass_, inertia_, fluid_mass_, depth_;
  std::vector<Vec2> g_lu_;  // force density at each Lagrangian point (Eq. 4.8)
  // Per point: its spread force g Δs_l and the cosine-delta stencil (Eq. 4.10-4.12) per axis.
  struct PointSpread {
    Vec2 force;
    std::array<int, 4> node_x, node_y;
    std::array<double, 4> weight_x, weight_y;
    int size_x, size_y;
  };
  std::vector<PointSpread> spread_;
  // ρ, Σ f e_x, Σ f e_y of the stored populations at every node ([k·cells + cell]), computed once
  // per fluid step for the IBM interpolation and the inside-fluid momentum.
  void compute_moments();
  std::vector<double> moments_;
  std::vector<int> row_lo_, row_hi_;  // per row, the nodes compute_moments() fills
  long moments_step_ = -1;
  std::vector<Vec2> ibm_force_lu_, fluid_force_;
  std::vector<double> ibm_torque_lu_, fluid_torque_;
  std::vector<Vec2> inside_p_;     // P_in of the last step (lattice units)
  std::vector<double> inside_l_;   // inside angular momentum (lattice units)
  double max_overlap_ = 0;
  SectionTimers timers_;
};

}  // namespace pfdem::ch4
