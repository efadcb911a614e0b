// A ch5 case file in SI units (DESIGN §3, §6 ch5): fluid, lattice (D2Q9 or D3Q15), faces,
// materials, PIBM particles (explicit positions, the regular array of §5.2.3, or random
// placement for the 2D sediment), full-IBM obstacle spheres (hybrid IBM-PIBM, Fig. 5.15), the
// DEM time-step strategy, the output plan and the validation references. Reading it validates
// every value (InputError naming the key), so nothing is written before the case is known good.
// Positions are stored as 3-vectors; a 2D case leaves z = 0 (vertical is y in 2D, z in 3D).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "pfdem/core/config.hpp"
#include "pfdem/core/vec.hpp"
#include "pfdem/dem/material.hpp"
#include "pfdem/ibm/cosine_delta.hpp"
#include "pfdem/lbm/boundaries.hpp"

namespace pfdem::ch5 {

// What a body is in the coupling.
enum class BodyKind {
  pibm,        // a PIBM particle: one Lagrangian point, moved by the DEM (Eq. 5.4-5.12)
  pibm_fixed,  // a PIBM point held in place (the 27-point cube of Fig. 5.15)
  ibm_fixed    // a large sphere resolved by full IBM surface points, held in place (Fig. 5.15)
};

struct BodySpec {
  Vec3 position_m = Vec3::Zero();
  double diameter_m = 0;
  double density_kg_m3 = 0;
  int material = 0;
  BodyKind kind = BodyKind::pibm;
};

// How the long fluid step meets the short contact step (DESIGN §5.1). The PIBM drag itself is
// integrated semi-implicitly in every DEM sub-step (pibm_solver.hpp), so only the contacts set N.
enum class DemTimeStep {
  subcycle,  // N DEM steps of safety·Δt_R per LBM step (real material)
  density    // the thesis's density enlargement (§4.2): contacts see λ× the inertia, Δt_R ∝ √λ
};

// The PIBM point's spreading stencil beside a wall (ibm::spreading_stencils, common/ibm).
using ibm::WallSpreading;

struct PibmCase {
  std::string name;
  int dim = 3;
  // Fluid (SI). The lattice fluid carries no gravity (no hydrostatic pressure); buoyancy is added
  // to each particle explicitly.
  double fluid_density_kg_m3 = 0;
  double viscosity_pa_s = 0;
  Vec3 gravity_m_s2 = Vec3(0, 0, -9.8);
  // Lattice: n[a] nodes of spacing dx along each axis, node i at (i + 1/2) dx (lbm/grid.hpp).
  double dx_m = 0;
  std::array<int, 3> n{1, 1, 1};
  double tau = 0;
  double dt_s = 0;  // Δt = dx² ν_lu / ν (Appendix B)
  std::array<lbm::BoundaryType, 6> faces{};  // [2 axis + side]
  // Bodies.
  std::vector<dem::Material> materials;  // index 0 is "wall"
  std::vector<BodySpec> bodies;
  WallSpreading wall_spreading = WallSpreading::absorb;
  double ibm_spacing_lu = 0.5;  // surface point spacing of the full-IBM spheres (thesis §4.3.2)
  // DEM.
  std::string contact = "hertz-mindlin";
  DemTimeStep timestep = DemTimeStep::density;
  double safety = 0.2;
  double density_factor = 1.0;  // λ (1 for subcycling)
  double max_overlap_fraction = 0.1;
  // Run.
  double end_time_s = 0;
  double series_every_s = 0;
  double field_every_s = 0;
  std::vector<double> snapshots_s;
  long long checkpoint_every = 0;  // LBM steps
  size_t sample = 0;               // particles written to particles.csv (0: all)
  int bottom_map_cells = 30;       // Fig. 5.11: squares per side of the bottom map
  // Validation.
  std::string study;
  double thesis_velocity_m_s = 0;  // Table 5.2 numerical result
  double tolerance = 0.03;
  bool strict_size = false;        // this size's Stokes row is a PASS/FAIL check (else INFO)
  // Terminal velocity: mean over the samples after window_start_s with the particle centre
  // between band[0] and band[1] of the box height (away from lid and floor).
  double window_start_s = 1.0;
  std::array<double, 2> band{0.2, 0.8};
  // Cost scaling (Fig. 5.14) and the PIBM-vs-IBM comparison.
  std::vector<long long> cost_counts;
  int cost_steps = 0;
  double ibm_sphere_diameter_lu = 0;  // conventional-IBM sphere of the comparison
  std::vector<long long> ibm_counts;
  int ibm_lattice_2d = 256, ibm_lattice_3d = 64;  // nodes per side of the comparison lattices

  Vec3 box_m() const { return Vec3(n[0] * dx_m, n[1] * dx_m, dim == 3 ? n[2] * dx_m : 0.0); }
  size_t moving_count() const;
};

// Reads and checks the whole case; config.finish() is the caller's.
PibmCase load_case(const Config& config, const std::string& name);

const std::vector<std::string>& study_names();

// The regular array of thesis §5.2.3 (Fig. 5.7): counts[0] × counts[1] (× counts[2] layers)
// particles, spread uniformly across the box horizontally (equal gaps between neighbours and to
// the side walls), layers `layer_gap` apart below a gap `top_gap` to the lid.
std::vector<Vec3> array_positions(int dim, const Vec3& box_m, const std::array<long long, 3>& counts,
                                  double diameter_m, double layer_gap_m, double top_gap_m,
                                  const std::string& key);

}  // namespace pfdem::ch5
