// The cost study of thesis §5.2.3 (Fig. 5.14) and the PIBM-vs-IBM comparison, as a benchmark
// run (DESIGN §4: speed is measured, never asserted in a test).
//  - series/cost_scaling.csv (n_particles,seconds_per_step,share_fluid_particle_force): for each
//    count of cost.counts, the case's particle (first [[particles]] entry) on a regular cubic
//    array filling the box, so that no two touch during the cost.steps timed LBM steps ("without
//    collisions", as Fig. 5.14); the share is the PIBM coupling's part of the coupled step.
//    A least-squares line through (n, seconds) and its R² go to validation.csv.
//  - series/ibm_vs_pibm.csv: for each count of cost.ibm_counts, in 2D (D2Q9) and 3D (D3Q15), the
//    wall time of one coupling pass (interpolation, momentum exchange, spreading:
//    ibm::apply_momentum_exchange) with one point per particle (PIBM) and with the points of a
//    conventionally resolved IBM particle of diameter cost.ibm_diameter lattice units at the
//    case's ibm.spacing (ch4's discs), on the same lattice, and the LBM step for scale.
#pragma once

#include "pibm_case.hpp"
#include "pfdem/io/run_folder.hpp"
#include "pfdem/io/table.hpp"

namespace pfdem::ch5 {

void run_cost_scaling(const PibmCase& c, int threads, const io::RunFolder& folder, io::ValidationTable& table);

}  // namespace pfdem::ch5
