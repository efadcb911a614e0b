// Parameters of a square-duct run (thesis §3.2.2, Table 3.1), read from the case file with their
// ranges checked (DESIGN §4). SI units throughout.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "grid.hpp"
#include "initial_condition.hpp"
#include "time_integration.hpp"

namespace pfdem {
class Config;
}

namespace pfdem::ch3 {

struct DuctCase {
  Grid grid;
  double density = 1000.0;  // [kg/m³], converts the kinematic pressure to Pa in the outputs
  double re_tau = 300.0;    // u_τ h/ν with h the duct side
  double u_tau = 0;         // [m/s]
  FlowParameters flow;      // ν and −dp/dx/ρ = 4u_τ²/h
  TimeParameters time;
  std::string fftw_planner = "estimate";
  double end_time = 0;       // [s]
  long long max_steps = 0;   // 0: until end_time
  double max_wall_s = 0;     // [s] of wall clock; 0: no limit (a link of a chain of runs)
  double initial_bulk_velocity = 0;  // [m/s]
  Perturbation perturbation;
  double stats_start = 0;    // [s]
  int stats_every = 10;      // steps between samples
  std::vector<std::array<double, 2>> probes;  // (y/h, z/h) of R_ww
  std::vector<double> profile_z;              // z/h of the profiles of Fig. 3.4–3.7
  int history_every = 10;       // steps
  double snapshot_interval = 0; // [s], 0: none
  int checkpoint_every = 1000;  // steps
  bool compare_with_reference = true;  // Gavrilakis rows PASS/FAIL (else INFO)
  double turnover() const { return grid.ly / (2.0 * u_tau); }  // h/(2u_τ), Table 3.2
};

DuctCase read_duct_case(const Config& cfg);

}  // namespace pfdem::ch3
