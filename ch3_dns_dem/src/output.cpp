#include "output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "operators.hpp"
#include "pfdem/core/log.hpp"

namespace pfdem::ch3 {

namespace {

// Gavrilakis (J. Fluid Mech. 244, 1992), the thesis's reference at Re_τ = 300: bulk Reynolds
// number U_b h/ν = 4410 (h the duct side).
constexpr double kGavrilakisReBulk = 4410.0;

std::string z_tag(double z_over_h) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "z%.2f", z_over_h);
  return buf;
}

std::vector<double> edges(int n, double d) {
  std::vector<double> e(size_t(n) + 1);
  for (int i = 0; i <= n; ++i) e[size_t(i)] = i * d;
  return e;
}

}  // namespace

void write_mms(const io::RunFolder& folder, const std::vector<MmsPoint>& points,
               io::ValidationTable& validation) {
  std::vector<double> h, ec, ed;
  for (const auto& p : points) h.push_back(p.h), ec.push_back(p.convection), ed.push_back(p.divergence);
  const auto pc = observed_orders(h, ec), pd = observed_orders(h, ed);
  io::CsvWriter csv(folder.series("mms.csv"),
                    {"n_cells", "h_m", "convection_error_m_s2", "divergence_error_1_s",
                     "convection_order", "divergence_order"});
  for (size_t i = 0; i < points.size(); ++i)
    csv.row({double(points[i].n), h[i], ec[i], ed[i], i ? pc[i - 1] : NAN, i ? pd[i - 1] : NAN});
  validation.check("MMS observed order, convective operator (finest pair)", pc.back(), 2.0, 0.1,
                   pc.back() >= 1.9, "-", "thesis Fig. 3.1 (second order)");
  validation.check("MMS observed order, divergence operator (finest pair)", pd.back(), 2.0, 0.1,
                   pd.back() >= 1.9, "-", "thesis Fig. 3.1 (second order)");
}

DuctOutput::DuctOutput(const io::RunFolder& folder, const DuctCase& c, double restart_time)
    : folder_(folder), case_(c), flow_series_(folder.vtk("flow.pvd")) {
  const std::vector<std::string> columns = {
      "t_s", "dt_s", "kappa", "bulk_velocity_m_s", "wall_shear_m2_s2", "u_tau_wall_m_s",
      "kinetic_energy_m2_s2", "max_divergence_1_s", "divergence_relative"};
  const auto file = folder.series("history.csv");
  std::vector<std::vector<double>> kept;
  if (restart_time >= 0 && std::filesystem::exists(file)) {
    for (const auto& row : io::read_csv(file).rows)
      if (!row.empty() && row[0] <= restart_time * (1 + 1e-12)) kept.push_back(row);
    flow_series_.resume(restart_time * (1 + 1e-12));
    snapshot_index_ = int(flow_series_.size());
  }
  history_ = io::CsvWriter(file, columns);
  for (const auto& row : kept) history_.row(row);
}

void DuctOutput::history(const FractionalStep& dns) {
  const Grid& g = dns.grid();
  const auto& vel = dns.velocity();
  HistoryValues h;
  h.time = dns.time(), h.dt = dns.dt(), h.kappa = dns.kappa();
  h.bulk_velocity = bulk_velocity(g, vel, dns.threads());
  h.wall_shear = wall_shear(g, vel, dns.flow().nu, dns.threads());
  h.kinetic_energy = kinetic_energy(g, vel, dns.threads());
  h.max_divergence = max_divergence(g, vel, dns.threads());
  h.max_velocity = max_velocity(g, vel, dns.threads());
  history(h);
}

void DuctOutput::history(const HistoryValues& h) {
  const Grid& g = case_.grid;
  const double rel =
      h.max_divergence * std::min({g.dx, g.dy, g.dz}) / std::max(h.max_velocity, 1e-300);
  max_rel_div_ = std::max(max_rel_div_, rel);
  const double volume = g.lx * g.ly * g.lz;
  history_.row({h.time, h.dt, h.kappa, h.bulk_velocity, h.wall_shear,
                std::sqrt(std::max(h.wall_shear, 0.0)), h.kinetic_energy / volume,
                h.max_divergence, rel});
}

void DuctOutput::snapshot(const FractionalStep& dns) {
  const Grid& g = dns.grid();
  const auto& vel = dns.velocity();
  io::RectilinearGrid r;
  r.x = edges(g.nx, g.dx), r.y = edges(g.ny, g.dy), r.z = edges(g.nz, g.dz);
  io::DataArray velocity{"velocity_m_s", 3, {}, {}}, pressure{"pressure_Pa", 1, {}, {}},
      vorticity{"vorticity_1_s", 3, {}, {}};
  velocity.values.reserve(3 * g.cells());
  pressure.values.reserve(g.cells());
  vorticity.values.reserve(3 * g.cells());
  const size_t sj = g.stride_j(), sk = g.stride_k();
  // Cell-centred velocity (mean of the two faces) and its central differences; the ghosts give
  // the one-sided differences at the walls.
  auto centre = [&](int i, int j, int k, double out[3]) {
    const size_t n = g.at(i, j, k);
    out[0] = 0.5 * (vel.u[n] + vel.u[n + 1]);
    out[1] = 0.5 * (vel.v[n] + vel.v[n + sj]);
    out[2] = 0.5 * (vel.w[n] + vel.w[n + sk]);
  };
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        double c[3], xp[3], xm[3], yp[3], ym[3], zp[3], zm[3];
        centre(i, j, k, c);
        centre(i == g.nx - 1 ? 0 : i + 1, j, k, xp);
        centre(i == 0 ? g.nx - 1 : i - 1, j, k, xm);
        double hy = 2 * g.dy, hz = 2 * g.dz;
        if (j + 1 < g.ny) centre(i, j + 1, k, yp); else std::copy(c, c + 3, yp), hy -= g.dy;
        if (j > 0) centre(i, j - 1, k, ym); else std::copy(c, c + 3, ym), hy -= g.dy;
        if (k + 1 < g.nz) centre(i, j, k + 1, zp); else std::copy(c, c + 3, zp), hz -= g.dz;
        if (k > 0) centre(i, j, k - 1, zm); else std::copy(c, c + 3, zm), hz -= g.dz;
        const double hx = 2 * g.dx;
        velocity.values.insert(velocity.values.end(), c, c + 3);
        pressure.values.push_back(case_.density * dns.pressure()[size_t(i) + size_t(g.nx) * (size_t(j) + size_t(g.ny) * size_t(k))]);
        vorticity.values.push_back((yp[2] - ym[2]) / hy - (zp[1] - zm[1]) / hz);
        vorticity.values.push_back((zp[0] - zm[0]) / hz - (xp[2] - xm[2]) / hx);
        vorticity.values.push_back((xp[1] - xm[1]) / hx - (yp[0] - ym[0]) / hy);
      }
  r.cell_data = {std::move(velocity), std::move(pressure), std::move(vorticity)};
  char name[32];
  std::snprintf(name, sizeof name, "flow_%04d.vtr", snapshot_index_++);
  io::write_vtr(folder_.vtk(name), r);
  flow_series_.add(dns.time(), folder_.vtk(name));
}

void DuctOutput::statistics(const DuctStatistics& stats, const FractionalStep& dns) const {
  const Grid& g = dns.grid();
  const CrossSection s = stats.quadrant_averaged();
  const double h = g.ly;
  auto rms = [](std::vector<double> var) {
    for (auto& x : var) x = std::sqrt(std::max(x, 0.0));
    return var;
  };
  const auto urms = rms(s.uu), vrms = rms(s.vv), wrms = rms(s.ww);
  // Profiles against y on the lower half (y/h ≤ ½) at each z/h (Fig. 3.4–3.7).
  for (double zq : case_.profile_z) {
    io::CsvWriter csv(folder_.series("profiles_" + z_tag(zq) + ".csv"),
                      {"y_m", "y_over_h", "z_over_h", "U_m_s", "V_m_s", "W_m_s", "u_rms_m_s",
                       "v_rms_m_s", "w_rms_m_s", "uv_m2_s2"});
    const auto U = profile_at(g, s.U, zq), V = profile_at(g, s.V, zq), W = profile_at(g, s.W, zq);
    const auto ur = profile_at(g, urms, zq), vr = profile_at(g, vrms, zq),
               wr = profile_at(g, wrms, zq), uv = profile_at(g, s.uv, zq);
    for (int j = 0; j < g.ny && (j + 0.5) * g.dy <= 0.5 * h + 1e-12; ++j) {
      const size_t q = size_t(j);
      csv.row({(j + 0.5) * g.dy, (j + 0.5) * g.dy / h, zq, U[q], V[q], W[q], ur[q], vr[q], wr[q],
               uv[q]});
    }
  }
  // The whole quadrant-averaged cross-section (Fig. 3.2b).
  {
    io::CsvWriter csv(folder_.series("secondary_flow.csv"),
                      {"y_m", "z_m", "U_m_s", "V_m_s", "W_m_s", "u_rms_m_s", "v_rms_m_s",
                       "w_rms_m_s"});
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j) {
        const size_t c = size_t(j) + size_t(g.ny) * size_t(k);
        csv.row({(j + 0.5) * g.dy, (k + 0.5) * g.dz, s.U[c], s.V[c], s.W[c], urms[c], vrms[c],
                 wrms[c]});
      }
  }
  // Streamwise two-point correlations R_ww(Δx) at the probes (Fig. 3.3).
  {
    std::vector<std::string> cols = {"dx_m", "dx_over_h"};
    for (const auto& p : stats.probes()) {
      char name[64];
      std::snprintf(name, sizeof name, "R_ww_y%.2f_z%.2f", p[0], p[1]);
      cols.push_back(name);
    }
    io::CsvWriter csv(folder_.series("two_point.csv"), cols);
    const auto r = stats.two_point();
    for (int d = 0; d <= g.nx / 2; ++d) {
      std::vector<double> row = {d * g.dx, d * g.dx / h};
      for (const auto& rp : r) row.push_back(rp[size_t(d)]);
      csv.row(row);
    }
  }
  // The mean cross-section as a one-cell-thick rectilinear grid for ParaView.
  io::RectilinearGrid r;
  r.x = {0.0, g.dx};
  r.y = edges(g.ny, g.dy), r.z = edges(g.nz, g.dz);
  auto add = [&](const std::string& name, const std::vector<const std::vector<double>*>& comps) {
    io::DataArray a{name, int(comps.size()), {}, {}};
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (const auto* f : comps) a.values.push_back((*f)[size_t(j) + size_t(g.ny) * size_t(k)]);
    r.cell_data.push_back(std::move(a));
  };
  add("mean_velocity_m_s", {&s.U, &s.V, &s.W});
  add("secondary_velocity_m_s", {&s.V, &s.W});
  add("rms_velocity_m_s", {&urms, &vrms, &wrms});
  io::write_vtr(folder_.vtk("mean_cross_section.vtr"), r);
}

void validate_duct(const DuctCase& c, const DuctStatistics& stats, const DuctOutput& out,
                   const FractionalStep& dns, io::ValidationTable& v) {
  const Grid& g = dns.grid();
  v.check("max |div u| after projection, relative to u_max/dx", out.max_relative_divergence(),
          0.0, 1e-12, out.max_relative_divergence() <= 1e-12, "-", "issue 6 (round-off)");
  const double turnovers = stats.samples() ? (dns.time() - c.stats_start) / c.turnover() : 0.0;
  v.info("averaging period", turnovers, 20.0, "turnovers h/(2u_tau)", "thesis Table 3.2");
  if (stats.samples() == 0) {
    log::warn("no statistics sampled (statistics.start_time {} s >= end)", c.stats_start);
    return;
  }
  // Physics rows are judged only after a long enough average (Table 3.2: 20 turnovers; we ask
  // for 10); a shorter run (e.g. a timing run) reports them as INFO.
  const bool judged = turnovers >= 10.0;
  const std::string short_note = judged ? "" : " (averaging too short: not judged)";
  const CrossSection s = stats.quadrant_averaged();
  double urms_max = 0, secondary_max = 0;
  for (size_t q = 0; q < s.uu.size(); ++q) {
    urms_max = std::max(urms_max, std::sqrt(std::max(s.uu[q], 0.0)));
    secondary_max = std::max(secondary_max, std::hypot(s.V[q], s.W[q]));
  }
  const double ub = stats.mean_bulk_velocity();
  const double re_b = ub * g.ly / c.flow.nu;
  const int jc = g.ny / 2, kc = g.nz / 2;
  auto at = [&](int j, int k) { return s.U[size_t(j) + size_t(g.ny) * size_t(k)]; };
  const double uc = (g.ny % 2 == 0 && g.nz % 2 == 0)
                        ? 0.25 * (at(jc - 1, kc - 1) + at(jc, kc - 1) + at(jc - 1, kc) + at(jc, kc))
                        : at(jc, kc);
  // Momentum balance: the time-mean wall shear equals the imposed u_τ² once the flow is
  // statistically steady (any residual is the change of bulk momentum over the period).
  const double u_tau_wall = std::sqrt(std::max(stats.mean_wall_shear(), 0.0));
  const std::string balance = "friction velocity from the mean wall shear" + short_note;
  const std::string balance_src = "imposed -dp/dx = 4 u_tau^2/h (thesis §3.2.2)";
  if (judged)
    v.check_relative(balance, u_tau_wall, c.u_tau, 0.05, "m/s", balance_src);
  else
    v.info(balance, u_tau_wall, c.u_tau, "m/s", balance_src);
  // A laminar duct has u' = 0: a near-wall peak of the streamwise rms of order 2.5–3 u_τ (typical
  // of wall turbulence at this Re_τ) marks a turbulent flow.
  const std::string rms = "peak streamwise rms u'/u_tau (turbulent if >= 1)" + short_note;
  if (judged)
    v.check(rms, urms_max / c.u_tau, 2.7, 1.0, urms_max / c.u_tau >= 1.0, "-",
            "near-wall peak of wall turbulence (laminar: 0)");
  else
    v.info(rms, urms_max / c.u_tau, 2.7, "-", "near-wall peak of wall turbulence (laminar: 0)");
  if (c.compare_with_reference && judged)
    v.check_relative("bulk Reynolds number U_b h/nu", re_b, kGavrilakisReBulk, 0.05, "-",
                     "Gavrilakis 1992 (thesis Fig. 3.4-3.7 reference)");
  else
    v.info("bulk Reynolds number U_b h/nu" +
               (c.compare_with_reference ? short_note : std::string(" (coarse grid, not compared)")),
           re_b, kGavrilakisReBulk, "-", "Gavrilakis 1992");
  v.info("bulk velocity", ub, kGavrilakisReBulk * c.flow.nu / g.ly, "m/s", "Gavrilakis 1992");
  v.info("centreline velocity", uc, NAN, "m/s", "thesis Fig. 3.4 (u_c)");
  v.info("centreline / bulk velocity", uc / ub, NAN, "-", "thesis Fig. 3.4");
  v.info("peak mean secondary velocity / bulk velocity", secondary_max / ub, NAN, "-",
         "thesis Fig. 3.2b");
  v.info("statistics samples", double(stats.samples()), NAN, "-", "");
}

}  // namespace pfdem::ch3
