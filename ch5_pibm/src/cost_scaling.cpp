#include "cost_scaling.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <limits>
#include <numbers>

#include "pibm_solver.hpp"
#include "pfdem/core/errors.hpp"
#include "pfdem/core/log.hpp"
#include "pfdem/core/rng.hpp"
#include "pfdem/core/timer.hpp"
#include "pfdem/ibm/immersed_boundary.hpp"
#include "pfdem/lbm/d2q9.hpp"
#include "pfdem/lbm/d3q15.hpp"

namespace pfdem::ch5 {

namespace {

// n particles on the nodes of a regular cubic (square) array filling the box: the first n of
// m^dim nodes, m = ⌈n^(1/dim)⌉, spacing box/m in each direction.
std::vector<Vec3> cubic_array(int dim, const Vec3& box, long long n, double diameter, const std::string& key) {
  const long long m = (long long)std::ceil(std::pow(double(n), 1.0 / dim) - 1e-9);
  std::vector<Vec3> out;
  for (long long k = 0; k < n; ++k) {
    Vec3 x = Vec3::Zero();
    long long rest = k;
    for (int a = 0; a < dim; ++a) {
      x[a] = (double(rest % m) + 0.5) * box[a] / double(m);
      rest /= m;
    }
    out.push_back(x);
  }
  for (int a = 0; a < dim; ++a)
    if (box[a] / double(m) <= diameter)
      throw InputError(key, format("{} particles of {} m", n, diameter),
                       format("a count whose cubic array leaves gaps in the {} m box", box[a]));
  return out;
}

// Wall seconds per step, the PIBM share of them, and the process's CPU seconds per step (the
// robust number on a shared machine: other jobs inflate wall time, not our CPU time).
struct StepCost {
  double wall_s, share, cpu_s;
};

template <class L>
StepCost time_steps(const PibmCase& c, int threads, int steps, size_t& contacts) {
  PibmSolver<L> solver(c, threads);
  solver.step();  // warm-up (first allocation of the force field, caches)
  const std::clock_t cpu0 = std::clock();
  const double before_pibm = solver.timers().total("pibm");
  double before = 0;
  for (const char* s : {"lbm", "pibm", "ibm", "dem"}) before += solver.timers().total(s);
  for (int k = 0; k < steps; ++k) solver.step();
  double after = 0;
  for (const char* s : {"lbm", "pibm", "ibm", "dem"}) after += solver.timers().total(s);
  const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  contacts = solver.dem().counters().contacts;
  return {(after - before) / steps, (solver.timers().total("pibm") - before_pibm) / (after - before), cpu / steps};
}

// One coupling pass (ibm::apply_momentum_exchange) over `points`, timed over repeats until at
// least `min_s` of wall time has passed; seconds per pass.
template <class L>
double time_coupling(lbm::Fluid<L>& fluid, const ibm::LagrangianPoints<L::dim>& points, int bodies, double min_s) {
  Stopwatch w;
  int repeats = 0;
  do {
    fluid.clear_force_field();
    ibm::apply_momentum_exchange(fluid, points, bodies);
    ++repeats;
  } while (w.seconds() < min_s);
  return w.seconds() / repeats;
}

template <class L>
void compare_with_ibm(const PibmCase& c, int threads, long long n, io::CsvWriter& csv, io::ValidationTable& table) {
  constexpr int dim = L::dim;
  const int side = dim == 3 ? c.ibm_lattice_3d : c.ibm_lattice_2d;
  std::array<int, dim> nodes;
  nodes.fill(side);
  lbm::Boundaries<dim> walls;
  for (int a = 0; a < dim; ++a) walls.set(a, lbm::BoundaryType::wall);
  lbm::Fluid<L> fluid(lbm::Grid<dim>(nodes), c.tau, walls, threads);
  const double r = 0.5 * c.ibm_sphere_diameter_lu;
  const double d_pibm = c.bodies[0].diameter_m / c.dx_m;
  Rng rng(12345);
  ibm::LagrangianPoints<dim> pibm, full;
  std::vector<ibm::RigidBody<dim>> bodies(static_cast<size_t>(n));
  for (long long i = 0; i < n; ++i) {
    for (int a = 0; a < dim; ++a)  // centres at least r + 2 nodes from every face
      bodies[size_t(i)].centre_lu[a] = r + 2 + rng.uniform() * (side - 1 - 2 * (r + 2));
    ibm::add_particle<dim>(pibm, int(i), d_pibm);
    if constexpr (dim == 3)
      ibm::add_sphere(full, int(i), r, c.ibm_spacing_lu);
    else
      ibm::add_circle(full, int(i), r, c.ibm_spacing_lu);
  }
  pibm.update(bodies);
  full.update(bodies);
  const double t_pibm = time_coupling(fluid, pibm, int(n), 0.2);
  const double t_ibm = time_coupling(fluid, full, int(n), 0.2);
  Stopwatch w;
  int steps = 0;
  fluid.clear_force_field();
  do {
    fluid.step();
    ++steps;
  } while (w.seconds() < 0.2);
  const double t_lbm = w.seconds() / steps;
  const double per = double(full.size()) / double(n);
  csv.row({double(dim), double(n), per, double(side), t_pibm, t_ibm, t_ibm / t_pibm, t_lbm,
           (t_lbm + t_ibm) / (t_lbm + t_pibm)});
  table.info(format("{}D, {} particles: coupling speed-up PIBM vs IBM ({} points per particle)", dim, n, per),
             t_ibm / t_pibm, per, "-",
             dim == 3 ? "thesis §5.2.3: 'hundreds of times' in 3D (reference: points per particle)"
                      : "thesis §5.2.3: 'dozens of times' in 2D (reference: points per particle)");
  table.info(format("{}D, {} particles: whole-step speed-up incl. LBM on {}^{} nodes", dim, n, side, dim),
             (t_lbm + t_ibm) / (t_lbm + t_pibm), per, "-", "same lattice for both");
  log::info("{}D, {} particles on {}^{} nodes: PIBM coupling {} s, IBM ({} points each) {} s, LBM step {} s",
            dim, n, side, dim, t_pibm, per, t_ibm, t_lbm);
}

// Least-squares line y = a + b x: slope b, intercept a and the coefficient of determination R².
std::array<double, 3> line_fit(const std::vector<double>& xs, const std::vector<double>& ys) {
  const double m = double(xs.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < xs.size(); ++i) {
    sx += xs[i];
    sy += ys[i];
    sxx += xs[i] * xs[i];
    sxy += xs[i] * ys[i];
  }
  const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx), intercept = (sy - slope * sx) / m;
  double ss_res = 0, ss_tot = 0;
  for (size_t i = 0; i < xs.size(); ++i) {
    ss_res += std::pow(ys[i] - intercept - slope * xs[i], 2);
    ss_tot += std::pow(ys[i] - sy / m, 2);
  }
  return {slope, intercept, ss_tot > 0 ? 1 - ss_res / ss_tot : 1.0};
}

}  // namespace

void run_cost_scaling(const PibmCase& c, int threads, const io::RunFolder& folder, io::ValidationTable& table) {
  io::CsvWriter csv(folder.series("cost_scaling.csv"),
                    {"n_particles", "seconds_per_step", "share_fluid_particle_force", "contacts", "cpu_seconds_per_step"});
  std::vector<double> xs, ys, cpus;
  for (long long n : c.cost_counts) {
    PibmCase k = c;
    BodySpec b = c.bodies[0];
    b.kind = BodyKind::pibm;
    k.bodies.clear();
    for (const Vec3& x : cubic_array(c.dim, c.box_m(), n, b.diameter_m, "cost.counts")) {
      b.position_m = x;
      k.bodies.push_back(b);
    }
    size_t contacts = 0;
    const StepCost cost = c.dim == 3 ? time_steps<lbm::D3Q15>(k, threads, c.cost_steps, contacts)
                                     : time_steps<lbm::D2Q9>(k, threads, c.cost_steps, contacts);
    csv.row({double(n), cost.wall_s, cost.share, double(contacts), cost.cpu_s});
    log::info("{} particles: {} s per LBM step ({} s CPU), {}% in the PIBM coupling, {} contacts", n,
              cost.wall_s, cost.cpu_s, 100 * cost.share, contacts);
    xs.push_back(double(n));
    ys.push_back(cost.wall_s);
    cpus.push_back(cost.cpu_s);
  }
  const auto [slope, intercept, r2] = line_fit(xs, ys);
  const auto [cpu_slope, cpu_intercept, cpu_r2] = line_fit(xs, cpus);
  table.check("cost per step linear in particle number: R^2 of the least-squares line (wall clock)", r2, 1.0, 0.02,
              r2 >= 0.98, "-", "Fig. 5.14 (issue 5: R^2 >= 0.98); timing on this machine");
  table.info("cost per particle per LBM step (slope, wall clock)", slope, std::numeric_limits<double>::quiet_NaN(), "s",
             format("intercept {} s per step", intercept));
  table.info("R^2 of the line through the CPU seconds per step", cpu_r2, 1.0, "-",
             format("CPU time: {} s per particle per step, intercept {} s", cpu_slope, cpu_intercept));
  io::CsvWriter cmp(folder.series("ibm_vs_pibm.csv"),
                    {"dim", "n_particles", "points_per_particle", "lattice_side", "pibm_coupling_s",
                     "ibm_coupling_s", "coupling_speedup", "lbm_step_s", "step_speedup"});
  for (long long n : c.ibm_counts) {
    compare_with_ibm<lbm::D2Q9>(c, threads, n, cmp, table);
    compare_with_ibm<lbm::D3Q15>(c, threads, n, cmp, table);
  }
}

}  // namespace pfdem::ch5
