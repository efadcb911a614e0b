// Validation rows of each ch5 study (DESIGN §3 validation.csv), computed from the run's series so
// that a restarted run validates its whole history. Every run reports the DEM strategy, the
// largest overlap and the momentum balance of the coupling; then per study:
//   single_particle: terminal velocity against Stokes' law (Eq. 5.13) and against the thesis's
//                    numerical value (Table 5.2); PASS/FAIL for h/d_p = 4 and 2 (the sizes the
//                    thesis keeps for its multi-particle runs), INFO for 4/3 and 1;
//   sediment:        when the lowest particle reaches the floor, the fastest settling, the
//                    share of time in the PIBM (thesis 84.4 %): INFO (the thesis gives figures);
//   porosity:        the same per run, and (whole study) the ordering of Fig. 5.13: the
//                    densest initial array settles first;
//   hybrid:          the obstacles hold particles (particles at rest above the floor): INFO.
#pragma once

#include <string>

#include "pibm_case.hpp"
#include "pfdem/io/table.hpp"

namespace pfdem::ch5 {

struct RunRecord {
  io::CsvData particles;  // series/particles.csv
  io::CsvData summary;    // series/summary.csv
  double max_overlap_ratio = 0;
  double max_momentum_mismatch = 0;  // max over steps of |ΣF_fluid + ΣF_bodies| / Σ|F_i|
  int substeps = 1;
  double dem_dt_s = 0;
  double drag_time_s = 0;
  double end_time_s = 0;
  double pibm_share = 0;      // wall-time share of the PIBM coupling
  double seconds_per_step = 0;
  double terminal_velocity_m_s = 0;  // single_particle: set by validate()
  double stokes_velocity_m_s = 0;
};

// Appends the study's rows; `prefix` names the run in a multi-run case ("d25: ").
void validate(const PibmCase& c, RunRecord& record, const std::string& prefix, io::ValidationTable& table);

// Stokes' law, Eq. 5.13: V_s = (ρ_p − ρ_f) d² g / (18 μ).
double stokes_velocity(const PibmCase& c);

}  // namespace pfdem::ch5
