#include "validation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pfdem/core/log.hpp"

namespace pfdem::ch5 {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double thesis_pibm_share = 0.844;  // §5.2.3: fluid-particle force share at t = 30 s

// Bound on the momentum mismatch: the delta weights sum to 1, so only round-off separates the
// spread force from the particles' force.
constexpr double momentum_bound = 1e-10;

std::string strategy(const PibmCase& c) {
  return c.timestep == DemTimeStep::density ? format("density enlargement x {}", c.density_factor)
                                            : std::string("subcycling, real material");
}

void common_rows(const PibmCase& c, const RunRecord& r, const std::string& pre, io::ValidationTable& t) {
  t.info(pre + "DEM sub-steps per LBM step (" + strategy(c) + ")", double(r.substeps), nan, "-",
         format("DESIGN 5.1; DEM dt = {} s, PIBM drag time m/C = {} s", r.dem_dt_s, r.drag_time_s));
  t.check(pre + "maximum overlap / radius", r.max_overlap_ratio, 0.0, c.max_overlap_fraction,
          r.max_overlap_ratio <= c.max_overlap_fraction, "-", "DESIGN 5.1 overlap check (" + strategy(c) + ")");
  t.check(pre + "momentum balance |sum F_fluid + sum F_particles| / sum |F_i| (max over steps)",
          r.max_momentum_mismatch, 0.0, momentum_bound, r.max_momentum_mismatch <= momentum_bound, "-",
          "Eq. 5.9 vs Eq. 5.12: the force spread equals minus the particle force");
}

// Time at which a summary column first drops to or below `level`; NaN if never.
double first_time_below(const io::CsvData& s, const std::string& column, double level) {
  const auto t = s.column("t_s"), v = s.column(column);
  for (size_t k = 0; k < t.size(); ++k)
    if (v[k] <= level) return t[k];
  return nan;
}

double last_value(const io::CsvData& s, const std::string& column) {
  const auto v = s.column(column);
  return v.empty() ? nan : v.back();
}

void single_particle(const PibmCase& c, RunRecord& r, const std::string& pre, io::ValidationTable& t) {
  const int up = c.dim - 1;
  const double height = c.box_m()[up];
  const auto ts = r.particles.column("t_s");
  const auto z = r.particles.column(up == 2 ? "z_m" : "y_m");
  const auto w = r.particles.column(up == 2 ? "w_m_s" : "v_m_s");
  double sum = 0, sum2 = 0;
  size_t count = 0;
  for (size_t k = 0; k < ts.size(); ++k) {
    if (ts[k] < c.window_start_s || z[k] < c.band[0] * height || z[k] > c.band[1] * height) continue;
    sum += -w[k];
    sum2 += w[k] * w[k];
    ++count;
  }
  const double v = count > 0 ? sum / double(count) : nan;
  const double spread = count > 1 ? std::sqrt(std::max(0.0, sum2 / double(count) - v * v)) : nan;
  const double vs = stokes_velocity(c);
  r.terminal_velocity_m_s = v;
  r.stokes_velocity_m_s = vs;
  const std::string what = pre + format("terminal velocity, h/d_p = {}", c.dx_m / c.bodies[0].diameter_m);
  const std::string source = format("Stokes' law Eq. 5.13 (tau = {}, Table 5.2; mean over {} samples)", c.tau, count);
  if (c.strict_size)
    t.check_relative(what, v, vs, c.tolerance, "m/s", source);
  else
    t.info(what, v, vs, "m/s", source + "; the thesis does not use this size further");
  if (c.thesis_velocity_m_s > 0)
    t.info(pre + "terminal velocity / thesis numerical value", v / c.thesis_velocity_m_s, 1.0, "-",
           format("Table 5.2 numerical result {} m/s", c.thesis_velocity_m_s));
  // The τ that would give Stokes' law. The PIBM slip velocity is W/(2 ρ A_p) (Eq. 5.12), i.e.
  // U/V_s = (2τ − 1)/d_lu + b with b the fluid's own velocity at the particle (self-induced flow
  // and confinement, independent of ν in Stokes flow); U/V_s = 1 at τ* = 1/2 + d_lu (1 − b)/2.
  const double d_lu = c.bodies[0].diameter_m / c.dx_m;
  const double b = v / vs - (2 * c.tau - 1) / d_lu;
  t.info(pre + "tau that would match Stokes' law (U/V_s = (2 tau - 1)/d_lu + b, b from this run)",
         0.5 + 0.5 * d_lu * (1 - b), c.tau, "-", "thesis §5.3: calibrate tau on a single particle");
  t.info(pre + "velocity fluctuation in the window (std / mean)", spread / v, 0.0, "-",
         "thesis §5.2.1: the particle may oscillate");
}

void sediment(const PibmCase& c, RunRecord& r, const std::string& pre, io::ValidationTable& t) {
  const double radius = 0.5 * c.bodies[0].diameter_m;
  t.info(pre + "time the lowest particle reaches the floor (centre <= 1.5 r)",
         first_time_below(r.summary, "min_height_m", 1.5 * radius), nan, "s", "Fig. 5.8, 5.13");
  t.info(pre + "lowest particle centre at the end", last_value(r.summary, "min_height_m"), nan, "m", "Fig. 5.13");
  const auto fastest = r.summary.column("max_settling_velocity_m_s");
  t.info(pre + "fastest settling velocity", fastest.empty() ? nan : *std::max_element(fastest.begin(), fastest.end()),
         stokes_velocity(c), "m/s", "Fig. 5.9 (reference: single-particle Stokes velocity)");
  t.info(pre + "share of step time in the PIBM coupling", r.pibm_share, thesis_pibm_share, "-",
         "thesis §5.2.3: 84.4 % at t = 30 s with 6610 contacts");
  t.info(pre + "wall seconds per LBM step", r.seconds_per_step, nan, "s", "this machine");
}

}  // namespace

double stokes_velocity(const PibmCase& c) {
  const BodySpec& b = c.bodies[0];
  const double g = c.gravity_m_s2.norm();
  return (b.density_kg_m3 - c.fluid_density_kg_m3) * b.diameter_m * b.diameter_m * g / (18.0 * c.viscosity_pa_s);
}

void validate(const PibmCase& c, RunRecord& r, const std::string& pre, io::ValidationTable& t) {
  common_rows(c, r, pre, t);
  if (c.study == "single_particle") single_particle(c, r, pre, t);
  if (c.study == "sediment" || c.study == "porosity" || c.study == "hybrid") sediment(c, r, pre, t);
  if (c.study == "hybrid") {
    const auto z = r.summary.column("resting_above_floor");
    t.info(pre + "particles resting above the floor at the end (held by obstacles or others)",
           z.empty() ? nan : z.back(), nan, "-", "Fig. 5.15");
  }
}

}  // namespace pfdem::ch5
