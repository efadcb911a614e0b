#include "validation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pfdem/core/log.hpp"

namespace pfdem::ch4 {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Time series of one disc from particles.csv.
struct Track {
  std::vector<double> t, x, y, u, v;
};
Track track(const io::CsvData& p, int id) {
  Track k;
  const auto t = p.column("t_s"), ids = p.column("id"), x = p.column("x_m"), y = p.column("y_m"),
             u = p.column("u_m_s"), v = p.column("v_m_s");
  for (size_t r = 0; r < t.size(); ++r)
    if (int(ids[r]) == id) {
      k.t.push_back(t[r]);
      k.x.push_back(x[r]);
      k.y.push_back(y[r]);
      k.u.push_back(u[r]);
      k.v.push_back(v[r]);
    }
  return k;
}

void overlap_row(const CoupledCase& c, const RunRecord& rec, const std::string& pre,
                 io::ValidationTable& table) {
  table.check(pre + "maximum overlap / radius", rec.max_overlap_ratio, 0.0, c.max_overlap_fraction,
              rec.max_overlap_ratio <= c.max_overlap_fraction, "-",
              c.timestep == DemTimeStep::density
                  ? format("DESIGN 5.1 overlap check (density x {})", c.density_factor)
                  : std::string("DESIGN 5.1 overlap check (subcycling)"));
}

// Largest settling speed (−v) and when it occurs.
std::pair<double, size_t> max_settling(const Track& k) {
  double best = 0;
  size_t at = 0;
  for (size_t r = 0; r < k.v.size(); ++r)
    if (-k.v[r] > best) {
      best = -k.v[r];
      at = r;
    }
  return {best, at};
}

void cavity(const CoupledCase& c, const RunRecord& rec, const std::string& pre, io::ValidationTable& t) {
  const Track k = track(rec.particles, 0);
  const auto [vmax, at] = max_settling(k);
  const double d = c.discs[0].diameter_m;
  const double re = c.fluid_density_kg_m3 * vmax * d / c.viscosity_pa_s;
  t.check_relative(pre + "maximum particle Reynolds number", re, c.reference_value,
                   c.reference_tolerance, "-", "Wan & Turek 2006 (Glowinski et al. 2001: 17.27); Fig. 4.5a");
  t.check_relative(pre + "maximum settling velocity", vmax, c.reference_velocity_m_s,
                   c.reference_tolerance, "m/s", "Wan & Turek 2006 Re_max x mu/(rho_f d); Fig. 4.4b");
  // Steady settling: how long |v| stays within 3 % of its maximum (the plateau before the
  // bottom wall decelerates the disc).
  double first = nan, last = nan;
  for (size_t r = 0; r < k.v.size(); ++r)
    if (-k.v[r] >= 0.97 * vmax) {
      if (std::isnan(first)) first = k.t[r];
      last = k.t[r];
    }
  const double plateau = last - first;
  t.check(pre + "steady settling plateau (|v| within 3% of max)", plateau, 0.1, 0.0, plateau >= 0.1,
          "s", "Wan & Turek 2006 Fig. 6: v reaches a plateau before the bottom");
  t.info(pre + "time of maximum velocity", at < k.t.size() ? k.t[at] : nan, nan, "s", "Fig. 4.4b");
  // At the plateau the drag balances the submerged weight: C_D = (ρ_p − ρ_f) g π d / (2 ρ_f v²).
  // The reference velocity needs a C_D that the same channel gives at that Re by neither the IBM
  // nor link bounce-back (tests/common/ibm/finite_re_drag_test.cpp: 2.9 at Re 17.3).
  const double drho = c.discs[0].density_kg_m3 - c.fluid_density_kg_m3, g = c.gravity_m_s2.norm();
  auto cd = [&](double v) { return drho * g * M_PI * d / (2 * c.fluid_density_kg_m3 * v * v); };
  t.info(pre + "drag coefficient at the maximum velocity (force balance)", cd(vmax),
         cd(c.reference_velocity_m_s), "-",
         "reference: the C_D that Re_max = 17.31 implies; a fixed disc in this channel at Re 17.3 "
         "gives 2.9 (IBM and bounce-back)");
}

void ten_cate(const CoupledCase& c, const RunRecord& rec, const std::string& pre, io::ValidationTable& t) {
  const Track k = track(rec.particles, 0);
  const double vmax = max_settling(k).first;
  t.check_relative(pre + "terminal (maximum) settling velocity", vmax, c.reference_velocity_m_s,
                   c.reference_tolerance, "m/s", "ten Cate et al. 2002 Table 1 (3D sphere); Fig. 4.7b");
  const double re = c.fluid_density_kg_m3 * vmax * c.discs[0].diameter_m / c.viscosity_pa_s;
  t.info(pre + "Reynolds number at terminal velocity", re, c.reference_value, "-",
         "ten Cate et al. 2002 Table 1");
}

void gondret(const CoupledCase& c, const RunRecord& rec, const std::string& pre, io::ValidationTable& t) {
  const Track k = track(rec.particles, 0);
  const double r = 0.5 * c.discs[0].diameter_m;
  // First impact: the first row where the disc moves up after falling; rebound: the largest
  // upward velocity after it (before falling again).
  double v_impact = 0;
  size_t impact = k.v.size();
  for (size_t i = 0; i + 1 < k.v.size(); ++i) {
    v_impact = std::max(v_impact, -k.v[i]);
    if (k.v[i] < 0 && k.v[i + 1] >= 0 && k.y[i] - r < 0.25 * r) {
      impact = i + 1;
      break;
    }
  }
  double v_rebound = 0, y_peak = nan;
  for (size_t i = impact; i < k.v.size() && k.v[i] >= 0; ++i) {
    v_rebound = std::max(v_rebound, k.v[i]);
    y_peak = k.y[i];
  }
  const double st = c.discs[0].density_kg_m3 * v_impact * c.discs[0].diameter_m / (9 * c.viscosity_pa_s);
  const double e = impact < k.v.size() ? v_rebound / v_impact : nan;
  const double e_dry = c.reference_value;  // Gondret et al. 2002, steel in air
  const double e_ref = e_dry * std::exp(-35.0 / st);
  t.check_absolute(pre + "restitution coefficient e = v_rebound / v_impact", e, e_ref,
                   c.reference_tolerance, "-",
                   "Gondret et al. 2002 via Legendre et al. 2006 fit e = e_dry exp(-35/St) at our St");
  t.info(pre + "impact Stokes number St = rho_p U d / (9 mu)", st, nan, "-", "Gondret et al. 2002 Fig. 6");
  t.info(pre + "impact velocity", v_impact, c.reference_velocity_m_s, "m/s",
         "Gondret et al. 2002 Fig. 3 (3D steel sphere, d = 3 mm, RV10)");
  t.info(pre + "first rebound height of the surface", y_peak - r, nan, "m", "Fig. 4.8");
}

void dkt(const CoupledCase& c, const RunRecord& rec, const std::string& pre, io::ValidationTable& t) {
  const Track a = track(rec.particles, 0), b = track(rec.particles, 1);
  const double r0 = 0.5 * c.discs[0].diameter_m, r1 = 0.5 * c.discs[1].diameter_m;
  // Kissing: the surface gap first falls below two lattice spacings (the L-J threshold keeps it
  // about one spacing, DEM lets it reach 0, thesis Fig. 4.12a). Tumbling: the pair turns from
  // one-above-the-other to side by side, |Δx| > |Δy|.
  const double kiss_gap = 2.0 * c.dx_m;
  double t_kiss = nan, t_tumble = nan, min_gap = std::numeric_limits<double>::infinity();
  const size_t n = std::min(a.t.size(), b.t.size());
  for (size_t i = 0; i < n; ++i) {
    const double dx = a.x[i] - b.x[i], dy = a.y[i] - b.y[i];
    const double gap = std::hypot(dx, dy) - r0 - r1;
    if (std::isnan(t_kiss) && gap < kiss_gap) t_kiss = a.t[i];
    if (!std::isnan(t_kiss) && a.t[i] - t_kiss < 0.5) min_gap = std::min(min_gap, gap);
    if (!std::isnan(t_kiss) && std::isnan(t_tumble) && std::abs(dx) > std::abs(dy)) t_tumble = a.t[i];
  }
  t.check_absolute(pre + "kissing time (surface gap < 2 dx)", t_kiss, c.reference_value,
                   c.reference_tolerance, "s", "Niu et al. 2006 / thesis Fig. 4.12a (read from the figure)");
  t.check(pre + "discs kiss, then tumble (side by side after kissing)", t_tumble, t_kiss, 0.0,
          !std::isnan(t_kiss) && !std::isnan(t_tumble) && t_tumble > t_kiss, "s",
          "thesis Fig. 4.9-4.10: drafting, kissing, tumbling");
  t.info(pre + "smallest surface gap in the 0.5 s after kissing", min_gap,
         c.repulsion == Repulsion::lennard_jones ? 1e-4 : 0.0, "m",
         "thesis Fig. 4.12a: ~0.01 cm with L-J, ~0 with DEM");
}

void sediment(const CoupledCase& c, const RunRecord& rec, const std::string& pre, io::ValidationTable& t) {
  const auto& s = rec.summary;
  const auto mean_y = s.column("mean_y_m");
  t.info(pre + "mean disc height at the end", mean_y.empty() ? nan : mean_y.back(), nan, "m",
         "Feng & Michaelides 2004 Fig. 8 / thesis Fig. 4.23 (figures only)");
  t.info(pre + "simulated time reached", rec.end_time_s, c.end_time_s, "s", "thesis Fig. 4.23 (t = 48 s)");
}

}  // namespace

void validate_across_runs(const std::vector<const CoupledCase*>& cases,
                          const std::vector<const RunRecord*>& records, io::ValidationTable& t) {
  if (cases.empty() || cases[0]->study != "ten_cate" || cases.size() < 2) return;
  // ten Cate's four fluids: the terminal velocity must rise from E1 to E4 as in the experiment
  // (the thesis compares these trends; a 2D disc is not a sphere, so the values differ).
  bool ordered = true;
  for (size_t r = 1; r < cases.size(); ++r) {
    const double a = max_settling(track(records[r - 1]->particles, 0)).first;
    const double b = max_settling(track(records[r]->particles, 0)).first;
    const bool ref_up = cases[r]->reference_velocity_m_s > cases[r - 1]->reference_velocity_m_s;
    ordered = ordered && ((b > a) == ref_up);
  }
  t.check("terminal velocity ordered as in ten Cate's fluids (E1 < E2 < E3 < E4)", ordered ? 1.0 : 0.0,
          1.0, 0.0, ordered, "-", "ten Cate et al. 2002 Table 1; thesis Fig. 4.7 (trend)");
}

void validate(const CoupledCase& c, const RunRecord& record, const std::string& prefix,
              io::ValidationTable& table) {
  if (record.particles.rows.empty()) return;
  if (c.study == "cavity_settling") cavity(c, record, prefix, table);
  if (c.study == "ten_cate") ten_cate(c, record, prefix, table);
  if (c.study == "gondret") gondret(c, record, prefix, table);
  if (c.study == "dkt") dkt(c, record, prefix, table);
  if (c.study == "sediment") sediment(c, record, prefix, table);
  overlap_row(c, record, prefix, table);
}

}  // namespace pfdem::ch4
