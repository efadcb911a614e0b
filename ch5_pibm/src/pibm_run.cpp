#include "pibm_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "cost_scaling.hpp"
#include "fluid_output.hpp"
#include "pibm_case.hpp"
#include "pibm_solver.hpp"
#include "pfdem/core/checkpoint.hpp"
#include "pfdem/core/config.hpp"
#include "pfdem/core/errors.hpp"
#include "pfdem/core/log.hpp"
#include "pfdem/core/progress.hpp"
#include "pfdem/io/run_folder.hpp"
#include "pfdem/io/table.hpp"
#include "pfdem/io/vtk.hpp"
#include "pfdem/lbm/d2q9.hpp"
#include "pfdem/lbm/d3q15.hpp"
#include "pfdem/lbm/mach.hpp"
#include "validation.hpp"

namespace pfdem::ch5 {

namespace {

namespace fs = std::filesystem;

struct RunPlan {
  std::string name;
  std::vector<std::string> overrides;
  fs::path dir;
  std::optional<Config> config;
  PibmCase setup;
};

void read_run_list(const Config& c) {
  for (size_t e = 0; e < c.table_count("runs"); ++e) {
    c.string("runs[" + std::to_string(e) + "].name");
    c.string("runs[" + std::to_string(e) + "].set", "");
    c.string("runs[" + std::to_string(e) + "].quick_set", "");
  }
  c.string("run.select", "");
}

// Output counters and running checks, stored in the checkpoint so a restart continues them.
struct OutputCounters {
  uint64_t next_series = 0;
  uint64_t next_field = 0;
  uint64_t next_snapshot = 0;
  double max_mismatch = 0;
};

template <class L>
class CoupledRun {
 public:
  static constexpr int dim = L::dim;
  static constexpr int up = dim - 1;  // vertical axis: y in 2D, z in 3D
  using V = Vec<dim>;

  CoupledRun(const RunPlan& plan, const RunOptions& options)
      : plan_(plan),
        options_(options),
        folder_(plan.dir, options.restart ? io::RunFolder::Mode::resume
                          : options.overwrite ? io::RunFolder::Mode::overwrite
                                              : io::RunFolder::Mode::fresh),
        solver_(plan.setup, options.threads) {
    const size_t moving = plan.setup.moving_count();
    const size_t every = plan.setup.sample > 0 && moving > plan.setup.sample
                             ? (moving + plan.setup.sample - 1) / plan.setup.sample
                             : 1;
    size_t seen = 0;
    for (size_t i = 0; i < plan.setup.bodies.size(); ++i)
      if (plan.setup.bodies[i].kind == BodyKind::pibm && seen++ % every == 0) sampled_.push_back(i);
  }

  RunRecord run() {
    const PibmCase& c = plan_.setup;
    folder_.write_case(plan_.config->resolved_toml());
    if (options_.restart) restore(*options_.restart);
    open_outputs();
    const long long first_step = solver_.steps();
    if (!options_.restart) write_events();
    log::info("{}: {} bodies, dt_LBM = {} s, {} DEM sub-steps of {} s, to t = {} s, output in {}",
              plan_.name, c.bodies.size(), c.dt_s, solver_.substeps(), solver_.dem_time_step_s(),
              c.end_time_s, folder_.root().string());
    Progress progress(plan_.name, c.end_time_s);
    Stopwatch wall;
    while (solver_.time_s() < c.end_time_s - 0.5 * c.dt_s) {
      try {
        solver_.step();
        check_state();
      } catch (const RuntimeFailure& e) {
        throw RuntimeFailure(std::string(e.what()) + "; last good checkpoint: " +
                             (folder_.checkpoint_dir() / "latest.chk").string());
      }
      {
        ScopedTimer t(output_timers_, "output");
        write_events();
      }
      progress.update(solver_.steps(), solver_.time_s());
      if (solver_.steps() % c.checkpoint_every == 0 || stop_requested()) write_checkpoint();
      if (stop_requested())
        throw RuntimeFailure(format("interrupted at t = {} s (step {}); checkpoint written, continue "
                                    "with --restart {}", solver_.time_s(), solver_.steps(),
                                    folder_.checkpoint_dir().string()));
    }
    progress.finish(solver_.steps(), solver_.time_s());
    write_checkpoint();
    RunRecord record;
    write_timing(wall.seconds(), solver_.steps() - first_step, record);
    particles_csv_ = {};
    summary_csv_ = {};
    record.particles = io::read_csv(folder_.series("particles.csv"));
    record.summary = io::read_csv(folder_.series("summary.csv"));
    record.max_overlap_ratio = solver_.max_overlap_ratio();
    record.max_momentum_mismatch = counters_.max_mismatch;
    record.substeps = solver_.substeps();
    record.dem_dt_s = solver_.dem_time_step_s();
    record.drag_time_s = solver_.drag_rate_1_s() > 0 ? 1.0 / solver_.drag_rate_1_s() : 0.0;
    record.end_time_s = solver_.time_s();
    io::ValidationTable table;
    validate(c, record, "", table);
    table.write(folder_.validation());
    return record;
  }

 private:
  void check_state() {
    const V on_fluid = solver_.force_on_fluid_n(), on_bodies = solver_.force_on_bodies_n();
    double scale = 0;
    for (size_t i = 0; i < solver_.fluid_force_n().size(); ++i) {
      const V& f = solver_.fluid_force_n()[i];
      if (!f.allFinite())
        throw RuntimeFailure(format("non-finite fluid force on body {} at t = {} s (step {})", i,
                                    solver_.time_s(), solver_.steps()));
      scale += f.norm() / (dim == 2 && solver_.kind(i) != BodyKind::ibm_fixed ? 2 * solver_.dem().particles.radius[i] : 1.0);
    }
    if (scale > 0) counters_.max_mismatch = std::max(counters_.max_mismatch, (on_fluid + on_bodies).norm() / scale);
    if (solver_.steps() % 500 == 0) {
      const double mach = lbm::lattice_mach(solver_.fluid().max_speed());
      if (!(mach <= lbm::mach_limit))
        throw RuntimeFailure(format("lattice Mach number {} (limit {}) at t = {} s (step {})", mach,
                                    lbm::mach_limit, solver_.time_s(), solver_.steps()));
    }
  }

  void open_outputs() {
    const bool append = options_.restart.has_value();
    const double t = solver_.time_s();
    if (append)
      for (const char* f : {"particles.csv", "summary.csv", "snapshots.csv", "bottom_map.csv"})
        io::keep_rows_until(folder_.series(f), t);
    std::vector<std::string> cols = dim == 3 ? std::vector<std::string>{"t_s", "id", "x_m", "y_m", "z_m", "u_m_s", "v_m_s", "w_m_s"}
                                             : std::vector<std::string>{"t_s", "id", "x_m", "y_m", "u_m_s", "v_m_s"};
    particles_csv_ = io::CsvWriter(folder_.series("particles.csv"), cols, append);
    summary_csv_ = io::CsvWriter(folder_.series("summary.csv"),
                                 {"t_s", "min_height_m", "mean_height_m", "max_height_m",
                                  "mean_vertical_velocity_m_s", "max_settling_velocity_m_s",
                                  "max_rising_velocity_m_s", "max_speed_m_s", "kinetic_energy_J",
                                  "contacts", "wall_contacts", "resting_above_floor",
                                  "max_overlap_ratio", "force_on_fluid_N", "force_on_particles_N",
                                  "momentum_mismatch"},
                                 append);
    snapshots_csv_ = io::CsvWriter(folder_.series("snapshots.csv"), {"t_s", "index"}, append);
    if (dim == 3)
      bottom_csv_ = io::CsvWriter(folder_.series("bottom_map.csv"),
                                  {"t_s", "i", "j", "x_m", "y_m", "mean_w_m_s", "count"}, append);
    fluid_pvd_ = io::PvdSeries(folder_.vtk("fluid.pvd"));
    particles_pvd_ = io::PvdSeries(folder_.vtk("particles.pvd"));
    fluid_pvd_.resume(t + (append ? 1e-12 : 0.0));
    particles_pvd_.resume(t + (append ? 1e-12 : 0.0));
  }

  void write_events() {
    const PibmCase& c = plan_.setup;
    const double t = solver_.time_s() + 1e-6 * c.dt_s;
    if (double(counters_.next_series) * c.series_every_s <= t) {
      write_series();
      counters_.next_series = uint64_t(std::floor(t / c.series_every_s)) + 1;
    }
    if (double(counters_.next_field) * c.field_every_s <= t) {
      write_fields(counters_.next_field);
      counters_.next_field = uint64_t(std::floor(t / c.field_every_s)) + 1;
    }
    while (counters_.next_snapshot < c.snapshots_s.size() && c.snapshots_s[counters_.next_snapshot] <= t)
      write_snapshot(counters_.next_snapshot++);
  }

  void write_series() {
    const PibmCase& c = plan_.setup;
    const auto& P = solver_.dem().particles;
    const double t = solver_.time_s();
    for (size_t i : sampled_) {
      std::vector<double> row{t, double(i)};
      for (int d = 0; d < dim; ++d) row.push_back(P.position[i][d]);
      for (int d = 0; d < dim; ++d) row.push_back(P.velocity[i][d]);
      particles_csv_.row(row);
    }
    const double vs = stokes_velocity(c);
    double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin, zmean = 0, wmean = 0;
    double settle = 0, rise = 0, speed = 0, kinetic = 0, resting = 0;
    size_t n = 0;
    for (size_t i = 0; i < P.size(); ++i) {
      if (c.bodies[i].kind != BodyKind::pibm) continue;
      const double z = P.position[i][up], w = P.velocity[i][up];
      zmin = std::min(zmin, z);
      zmax = std::max(zmax, z);
      zmean += z;
      wmean += w;
      settle = std::max(settle, -w);
      rise = std::max(rise, w);
      speed = std::max(speed, P.velocity[i].norm());
      kinetic += 0.5 * solver_.mass_kg(i) * P.velocity[i].squaredNorm();
      if (P.velocity[i].norm() < 0.1 * vs && z > 3 * P.radius[i]) resting += 1;
      ++n;
    }
    zmean /= double(std::max<size_t>(n, 1));
    wmean /= double(std::max<size_t>(n, 1));
    const auto& k = solver_.dem().counters();
    const double scale = summary_scale();
    summary_csv_.row({t, zmin, zmean, zmax, wmean, settle, rise, speed, kinetic, double(k.contacts),
                      double(k.wall_contacts), resting, solver_.max_overlap_ratio(),
                      solver_.force_on_fluid_n()[up], solver_.force_on_bodies_n()[up],
                      scale > 0 ? (solver_.force_on_fluid_n() + solver_.force_on_bodies_n()).norm() / scale : 0.0});
  }

  double summary_scale() const {
    double scale = 0;
    for (size_t i = 0; i < solver_.fluid_force_n().size(); ++i)
      scale += solver_.fluid_force_n()[i].norm() /
               (dim == 2 && solver_.kind(i) != BodyKind::ibm_fixed ? 2 * solver_.dem().particles.radius[i] : 1.0);
    return scale;
  }

  void write_fields(uint64_t index) {
    char name[64];
    std::snprintf(name, sizeof name, "fluid_%05llu.vti", (unsigned long long)index);
    io::write_vti(folder_.vtk(name), fluid_to_image(solver_));
    fluid_pvd_.add(solver_.time_s(), folder_.vtk(name));
    std::snprintf(name, sizeof name, "particles_%05llu.vtp", (unsigned long long)index);
    io::write_vtp(folder_.vtk(name), particles_to_vtp(solver_));
    particles_pvd_.add(solver_.time_s(), folder_.vtk(name));
  }

  // Thesis snapshot times: every body as CSV (Fig. 5.5-5.9, 5.12, 5.15), the fluid slice
  // (Fig. 5.4-5.6, 5.10), the fluid .vti and, in 3D, the 30 × 30 bottom map (Fig. 5.11).
  void write_snapshot(uint64_t index) {
    const PibmCase& c = plan_.setup;
    const auto& P = solver_.dem().particles;
    char name[64];
    std::snprintf(name, sizeof name, "snapshot_%04llu.csv", (unsigned long long)index);
    io::CsvWriter csv(folder_.series(name), {"id", "x_m", "y_m", "z_m", "r_m", "u_m_s", "v_m_s", "w_m_s", "kind"});
    for (size_t i = 0; i < P.size(); ++i) {
      const Vec3 x = dim == 3 ? Vec3(P.position[i][0], P.position[i][1], P.position[i][dim - 1])
                              : Vec3(P.position[i][0], P.position[i][1], 0.0);
      const Vec3 v = dim == 3 ? Vec3(P.velocity[i][0], P.velocity[i][1], P.velocity[i][dim - 1])
                              : Vec3(P.velocity[i][0], P.velocity[i][1], 0.0);
      csv.row({double(i), x[0], x[1], x[2], P.radius[i], v[0], v[1], v[2], double(int(c.bodies[i].kind))});
    }
    std::snprintf(name, sizeof name, "slice_%04llu.csv", (unsigned long long)index);
    write_slice(solver_, folder_.series(name));
    std::snprintf(name, sizeof name, "snapshot_%04llu.vti", (unsigned long long)index);
    io::write_vti(folder_.vtk(name), fluid_to_image(solver_));
    if constexpr (dim == 3) {
      // Fig. 5.11: the floor split into m × m squares; each holds the mean vertical velocity of
      // the particles whose centre lies above it (NaN where none).
      const int m = c.bottom_map_cells;
      const Vec3 box = c.box_m();
      std::vector<double> sum(size_t(m * m), 0.0), count(size_t(m * m), 0.0);
      for (size_t i = 0; i < P.size(); ++i) {
        if (c.bodies[i].kind != BodyKind::pibm) continue;
        const int a = std::clamp(int(P.position[i][0] / box[0] * m), 0, m - 1);
        const int b = std::clamp(int(P.position[i][1] / box[1] * m), 0, m - 1);
        sum[size_t(a + m * b)] += P.velocity[i][2];
        count[size_t(a + m * b)] += 1;
      }
      for (int b = 0; b < m; ++b)
        for (int a = 0; a < m; ++a) {
          const size_t s = size_t(a + m * b);
          bottom_csv_.row({solver_.time_s(), double(a), double(b), (a + 0.5) * box[0] / m, (b + 0.5) * box[1] / m,
                           count[s] > 0 ? sum[s] / count[s] : std::numeric_limits<double>::quiet_NaN(), count[s]});
        }
    }
    snapshots_csv_.row({solver_.time_s(), double(index)});
    log::info("snapshot {} at t = {} s", index, solver_.time_s());
  }

  void write_checkpoint() {
    CheckpointWriter out;
    out.put_string(options_.case_name);
    out.put_string(plan_.name);
    out.put(counters_);
    solver_.save(out);
    out.commit(folder_.checkpoint_dir() / "latest.chk");
  }

  void restore(const fs::path& from) {
    CheckpointReader in(from);
    const std::string case_name = in.get_string(), run_name = in.get_string();
    if (case_name != options_.case_name || run_name != plan_.name)
      throw InputError("--restart", from.string(),
                       format("a checkpoint of case {} run {} (this is case {} run {})",
                              options_.case_name, plan_.name, case_name, run_name));
    counters_ = in.get<OutputCounters>();
    solver_.load(in);
    log::info("restarted from {} at t = {} s (step {})", in.file().string(), solver_.time_s(), solver_.steps());
  }

  void write_timing(double wall_s, long long steps, RunRecord& record) {
    io::CsvWriter csv(folder_.series("timing.csv"), {"section", "seconds", "share"});
    const char* sections[] = {"lbm", "pibm", "ibm", "dem"};
    double parts = 0;
    for (const char* s : sections) parts += solver_.timers().total(s);
    for (const char* s : sections) {
      const double v = solver_.timers().total(s);
      csv.row_text({s, format("{}", v), format("{}", parts > 0 ? v / parts : 0.0)});
      log::info("time in {}: {} s ({}% of the coupled step)", s, v, parts > 0 ? 100 * v / parts : 0.0);
    }
    const double output = output_timers_.total("output");
    csv.row_text({"output", format("{}", output), format("{}", output / wall_s)});
    csv.row_text({"total", format("{}", wall_s), "1"});
    record.pibm_share = parts > 0 ? solver_.timers().total("pibm") / parts : 0.0;
    record.seconds_per_step = steps > 0 ? parts / double(steps) : 0.0;
    log::info("{} steps in {} s ({} s per step without output; output {} s)", steps, wall_s,
              record.seconds_per_step, output);
  }

  const RunPlan& plan_;
  const RunOptions& options_;
  io::RunFolder folder_;
  PibmSolver<L> solver_;
  std::vector<size_t> sampled_;
  OutputCounters counters_;
  io::CsvWriter particles_csv_, summary_csv_, snapshots_csv_, bottom_csv_;
  io::PvdSeries fluid_pvd_, particles_pvd_;
  SectionTimers output_timers_;
};

RunRecord run_one(const RunPlan& plan, const RunOptions& options) {
  if (plan.setup.dim == 2) {
    CoupledRun<lbm::D2Q9> run(plan, options);
    return run.run();
  }
  CoupledRun<lbm::D3Q15> run(plan, options);
  return run.run();
}

// Table 5.2 of the thesis next to ours (single_particle).
void write_table_5_2(const fs::path& file, const std::vector<RunPlan>& plans, const std::vector<RunRecord>& records) {
  io::CsvWriter csv(file, {"h_over_d", "d_m", "tau", "dt_s", "stokes_m_s", "pibm_m_s", "thesis_m_s",
                           "error_vs_stokes", "thesis_error_vs_stokes"});
  for (size_t r = 0; r < plans.size(); ++r) {
    const PibmCase& c = plans[r].setup;
    const RunRecord& k = records[r];
    const double vs = k.stokes_velocity_m_s;
    const double thesis = c.thesis_velocity_m_s > 0 ? c.thesis_velocity_m_s : std::numeric_limits<double>::quiet_NaN();
    csv.row({c.dx_m / c.bodies[0].diameter_m, c.bodies[0].diameter_m, c.tau, c.dt_s, vs, k.terminal_velocity_m_s,
             thesis, k.terminal_velocity_m_s / vs - 1, thesis / vs - 1});
  }
}

// Fig. 5.13: the densest initial array (most particles) settles first. Compared by the time the
// lowest particle reaches the floor when every run got there, else by its height at the end.
void porosity_order(const std::vector<RunPlan>& plans, const std::vector<RunRecord>& records,
                    io::ValidationTable& table) {
  if (plans.size() < 2) return;
  std::vector<size_t> order(plans.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return plans[a].setup.moving_count() > plans[b].setup.moving_count();
  });
  bool all_reached = true;
  std::vector<double> metric;
  for (size_t i : order) {
    const auto t = records[i].summary.column("t_s"), h = records[i].summary.column("min_height_m");
    const double floor = 1.5 * 0.5 * plans[i].setup.bodies[0].diameter_m;
    double reached = std::numeric_limits<double>::quiet_NaN();
    for (size_t k = 0; k < t.size(); ++k)
      if (h[k] <= floor) {
        reached = t[k];
        break;
      }
    if (std::isnan(reached)) all_reached = false;
    metric.push_back(reached);
  }
  if (!all_reached) {
    metric.clear();
    for (size_t i : order) metric.push_back(records[i].summary.column("min_height_m").back());
  }
  bool ordered = true;
  for (size_t k = 1; k < metric.size(); ++k) ordered = ordered && metric[k - 1] < metric[k];
  std::string names;
  for (size_t k = 0; k < order.size(); ++k) names += (k ? " < " : "") + plans[order[k]].name + format(" ({})", metric[k]);
  table.check(std::string("densest array settles first (") + (all_reached ? "time to the floor, s" : "lowest centre at the end, m") + "): " + names,
              metric.front(), metric.back(), 0.0, ordered, all_reached ? "s" : "m",
              "Fig. 5.13: efficiency increases as the initial porosity decreases");
}

}  // namespace

int run_study(const RunOptions& options) {
  // 1. Every run's parameters, checked before anything is written.
  const Config top = Config::load(options.case_file, options.quick, options.overrides);
  const std::string select = top.string("run.select", "");
  std::vector<RunPlan> plans;
  const size_t entries = top.table_count("runs");
  if (entries == 0) {
    plans.push_back({options.case_name, options.overrides, options.out_dir, {}, {}});
  } else {
    for (size_t e = 0; e < entries; ++e) {
      const std::string k = "runs[" + std::to_string(e) + "].";
      RunPlan p;
      p.name = top.string(k + "name");
      if (!select.empty() && select != p.name) continue;
      p.overrides = split_set_list(top.string(k + "set", ""));
      // A run's `set` holds its physics and full-mode plan; `quick_set` what --quick changes
      // after it (a run's end time, say, which would otherwise override [quick]).
      if (options.quick)
        for (const std::string& q : split_set_list(top.string(k + "quick_set", ""))) p.overrides.push_back(q);
      p.overrides.insert(p.overrides.end(), options.overrides.begin(), options.overrides.end());
      p.dir = options.out_dir / p.name;
      plans.push_back(std::move(p));
    }
    if (plans.empty()) throw InputError("run.select", select, "the name of one of the [[runs]]");
  }
  if (options.restart && plans.size() != 1)
    throw InputError("--restart", options.restart->string(), "a checkpoint of one run: add --set run.select=NAME");
  for (RunPlan& p : plans) {
    p.config.emplace(Config::load(options.case_file, options.quick, p.overrides));
    read_run_list(*p.config);
    p.setup = load_case(*p.config, p.name);
    p.config->finish();
  }
  read_run_list(top);

  if (plans.front().setup.study == "cost_scaling") {
    io::RunFolder folder(options.out_dir, options.overwrite ? io::RunFolder::Mode::overwrite : io::RunFolder::Mode::fresh);
    folder.write_case(plans.front().config->resolved_toml());
    io::ValidationTable table;
    run_cost_scaling(plans.front().setup, options.threads, folder, table);
    table.write(folder.validation());
    table.log_summary();
    return options.strict && table.any_failed() ? 3 : 0;
  }

  // 2. The runs, each in its own folder; the top folder gathers the validation rows.
  std::optional<io::RunFolder> top_folder;
  if (entries > 0) {
    top_folder.emplace(options.out_dir, options.restart ? io::RunFolder::Mode::resume
                                        : options.overwrite ? io::RunFolder::Mode::overwrite
                                                            : io::RunFolder::Mode::fresh);
    top_folder->write_case(top.resolved_toml());
  }
  io::ValidationTable table;
  std::vector<RunRecord> records;
  for (const RunPlan& p : plans) {
    RunRecord record = run_one(p, options);
    validate(p.setup, record, entries > 0 ? p.name + ": " : "", table);
    records.push_back(std::move(record));
  }
  if (top_folder) {
    log::open_file(options.out_dir / "log.txt");
    const std::string& study = plans.front().setup.study;
    if (study == "single_particle") write_table_5_2(top_folder->series("table5_2.csv"), plans, records);
    if (study == "porosity") porosity_order(plans, records, table);
    table.write(top_folder->validation());
  }
  table.log_summary();
  return options.strict && table.any_failed() ? 3 : 0;
}

}  // namespace pfdem::ch5
