// A ch4 case file in SI units (DESIGN §3, §6 ch4): fluid, lattice, face conditions, materials,
// discs, the DEM time-step strategy, the output plan and what the validation compares with.
// Reading it validates every value (InputError naming the key), so nothing is written to disk
// before the whole case is known to be good.
#pragma once

#include <string>
#include <vector>

#include "pfdem/core/config.hpp"
#include "pfdem/core/units.hpp"
#include "pfdem/core/vec.hpp"
#include "pfdem/dem/material.hpp"
#include "pfdem/ibm/cosine_delta.hpp"
#include "pfdem/lbm/boundaries.hpp"

namespace pfdem::ch4 {

struct DiscSpec {
  Vec2 position_m;
  double diameter_m = 0;
  double density_kg_m3 = 0;
  int material = 0;
};

// How the long fluid step meets the short contact step (DESIGN §5.1, thesis §4.2).
enum class DemTimeStep {
  subcycle,  // N DEM steps of safety·Δt_R per LBM step, fluid force frozen (Owen et al.)
  density    // the thesis's density enlargement: Δt_R of λρ (Δt_R ∝ √λ), then N sub-steps
};

// Inter-particle force beside the DEM contact law: the Lennard-Jones-type threshold repulsion
// that Niu et al. (2006) use for the DKT (lennard_jones.hpp), or none.
enum class Repulsion { none, lennard_jones };

// How the momentum of the fluid inside a disc enters its equation of motion (coupled_solver.hpp).
enum class InternalFluid { lattice, none };

struct CoupledCase {
  std::string name;
  // Fluid (SI).
  double fluid_density_kg_m3 = 0;
  double viscosity_pa_s = 0;
  Vec2 gravity_m_s2 = Vec2(0, -9.81);
  // Lattice: nx × ny nodes of spacing dx, node i at (i + 1/2) dx (lbm/grid.hpp), so the box is
  // nx dx wide. Δt = dx² ν_lu / ν (Appendix B).
  double dx_m = 0;
  int nx = 0, ny = 0;
  double tau = 0;
  double dt_s = 0;
  lbm::Boundaries<2> boundaries;
  // IBM: Lagrangian point spacing Δs_l in lattice units (thesis §4.3.2: 0.29 h; 0.49 h and 0.89 h
  // give almost identical results).
  double marker_spacing_lu = 0.29;
  InternalFluid internal_fluid = InternalFluid::lattice;
  ibm::WallSpreading wall_spreading = ibm::WallSpreading::renormalize;
  // Particles.
  std::vector<dem::Material> materials;  // wall material is index 0 ("wall")
  std::vector<DiscSpec> discs;
  double disc_depth_m = 0;  // 0: each disc as thick as its diameter (DESIGN §5.1)
  // DEM.
  std::string contact = "hertz-mindlin";
  DemTimeStep timestep = DemTimeStep::subcycle;
  double safety = 0.2;          // Δt_DEM = safety · Δt_R (Eq. 4.16)
  double density_factor = 1.0;  // λ of the density enlargement (1 for subcycling)
  double max_overlap_fraction = 0.1;
  Repulsion repulsion = Repulsion::none;
  double lj_epsilon_j = 0;      // ε of the threshold repulsion
  double lj_threshold_m = 0;    // surface gap below which it acts (ζ)
  // Run.
  double end_time_s = 0;
  double series_every_s = 0;
  double field_every_s = 0;            // .vti/.vtp series
  std::vector<double> snapshots_s;     // extra particle snapshots (Fig. 4.13-4.23)
  long long checkpoint_every = 0;      // LBM steps
  double stop_gap_to_open_face_m = 0;  // stop when a disc gets this close to an open face
  // Validation: which study's checks apply and its reference values.
  std::string study;
  double reference_velocity_m_s = 0;   // ten Cate u∞ / Wan & Turek v_max
  double reference_value = 0;          // Re_max, kissing time, ...
  double reference_tolerance = 0;
};

// Reads and checks the whole case; config.finish() is the caller's.
CoupledCase load_case(const Config& config, const std::string& name);

// The study names that pick the validation rows (validation.hpp).
const std::vector<std::string>& study_names();

}  // namespace pfdem::ch4
