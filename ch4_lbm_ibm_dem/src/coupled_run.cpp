#include "coupled_run.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

#include "coupled_case.hpp"
#include "coupled_solver.hpp"
#include "fluid_output.hpp"
#include "pfdem/core/checkpoint.hpp"
#include "pfdem/core/config.hpp"
#include "pfdem/core/errors.hpp"
#include "pfdem/core/log.hpp"
#include "pfdem/core/progress.hpp"
#include "pfdem/io/run_folder.hpp"
#include "pfdem/io/table.hpp"
#include "pfdem/io/vtk.hpp"
#include "pfdem/lbm/mach.hpp"
#include "validation.hpp"

namespace pfdem::ch4 {

namespace {

namespace fs = std::filesystem;

struct RunPlan {
  std::string name;
  std::vector<std::string> overrides;
  fs::path dir;
  std::optional<Config> config;
  CoupledCase setup;
};

// Marks the [[runs]] table and run.select as read in a run's own config.
void read_run_list(const Config& c) {
  for (size_t e = 0; e < c.table_count("runs"); ++e) {
    c.string("runs[" + std::to_string(e) + "].name");
    c.string("runs[" + std::to_string(e) + "].set", "");
  }
  c.string("run.select", "");
}

// Output counters, stored in the checkpoint so a restart continues them.
struct OutputCounters {
  uint64_t next_series = 0;
  uint64_t next_field = 0;
  uint64_t next_snapshot = 0;
};

class CoupledRun {
 public:
  CoupledRun(const RunPlan& plan, const RunOptions& options)
      : plan_(plan),
        options_(options),
        folder_(plan.dir, options.restart ? io::RunFolder::Mode::resume
                          : options.overwrite ? io::RunFolder::Mode::overwrite
                                              : io::RunFolder::Mode::fresh),
        solver_(plan.setup, options.threads) {}

  RunRecord run() {
    const CoupledCase& c = plan_.setup;
    folder_.write_case(plan_.config->resolved_toml());
    if (options_.restart) restore(*options_.restart);
    open_outputs();
    if (!options_.restart) write_events();
    // A checkpoint of the initial state, so that a run that fails before its first periodic
    // checkpoint still leaves a good one behind (program contract, DESIGN §3).
    if (!options_.restart) write_checkpoint();
    log::info("{}: {} discs, dt_LBM = {} s, {} DEM sub-steps of {} s, to t = {} s, output in {}",
              plan_.name, c.discs.size(), c.dt_s, solver_.substeps(), solver_.dem_time_step_s(),
              c.end_time_s, folder_.root().string());
    Progress progress(plan_.name, c.end_time_s);
    Stopwatch wall;
    bool stopped_early = false;
    while (solver_.time_s() < c.end_time_s - 0.5 * c.dt_s) {
      try {
        solver_.step();
        check_state();
      } catch (const RuntimeFailure& e) {
        throw RuntimeFailure(std::string(e.what()) + format("; last good checkpoint: {} (t = {} s)",
                             (folder_.checkpoint_dir() / "latest.chk").string(), last_checkpoint_s_));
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
      if (near_open_face()) {
        stopped_early = true;
        break;
      }
    }
    progress.finish(solver_.steps(), solver_.time_s());
    if (stopped_early) {
      ScopedTimer t(output_timers_, "output");
      write_series();
    }
    write_checkpoint();
    write_timing(wall.seconds());
    particles_csv_ = {};
    summary_csv_ = {};
    RunRecord record;
    record.particles = io::read_csv(folder_.series("particles.csv"));
    record.summary = io::read_csv(folder_.series("summary.csv"));
    record.max_overlap_ratio = solver_.max_overlap_ratio();
    record.end_time_s = solver_.time_s();
    io::ValidationTable table;
    validate(c, record, "", table);
    table.write(folder_.validation());
    return record;
  }

 private:
  void check_state() {
    for (const Vec2& f : solver_.fluid_force_n())
      if (!std::isfinite(f.x()) || !std::isfinite(f.y()))
        throw RuntimeFailure(format("non-finite fluid force on a disc at t = {} s (step {})",
                                    solver_.time_s(), solver_.steps()));
    if (solver_.steps() % 200 == 0) {
      const double mach = lbm::lattice_mach(solver_.fluid().max_speed());
      if (!(mach <= lbm::mach_limit))
        throw RuntimeFailure(format("lattice Mach number {} (limit {}) at t = {} s (step {}), {}: "
                                    "the flow is too fast for this lattice (smaller dx or larger tau)",
                                    mach, lbm::mach_limit, solver_.time_s(), solver_.steps(),
                                    where_fastest()));
    }
  }

  // "node (i, j) at (x, y) m, disc k nearest (centre d m away, speed |u| m/s, overlap …)": where
  // a blow-up starts, for the error message.
  std::string where_fastest() const {
    const auto& fluid = solver_.fluid();
    const auto node = fluid.grid().coordinates(fluid.fastest_cell());
    const double dx = plan_.setup.dx_m;
    const Vec2 at((node[0] + 0.5) * dx, (node[1] + 0.5) * dx);
    std::string text = format("node ({}, {}) at ({}, {}) m", node[0], node[1], at.x(), at.y());
    const auto& P = solver_.dem().particles;
    if (P.size() == 0) return text;
    size_t nearest = 0;
    for (size_t i = 1; i < P.size(); ++i)
      if ((P.position[i] - at).norm() < (P.position[nearest] - at).norm()) nearest = i;
    return text + format(", disc {} nearest (centre {} m away, speed {} m/s, largest overlap so "
                         "far {} of a radius)", nearest, (P.position[nearest] - at).norm(),
                         P.velocity[nearest].norm(), solver_.max_overlap_ratio());
  }

  // Stops a run whose disc is about to leave through an open face (the DKT channel bottom).
  bool near_open_face() const {
    const CoupledCase& c = plan_.setup;
    if (c.stop_gap_to_open_face_m <= 0) return false;
    const auto& P = solver_.dem().particles;
    const double box[2] = {c.nx * c.dx_m, c.ny * c.dx_m};
    for (size_t i = 0; i < P.size(); ++i)
      for (int axis = 0; axis < 2; ++axis)
        for (int side = 0; side < 2; ++side) {
          if (c.boundaries.face(axis, side).type != lbm::BoundaryType::open) continue;
          const double gap = side == 0 ? P.position[i][axis] - P.radius[i]
                                       : box[axis] - P.position[i][axis] - P.radius[i];
          if (gap < c.stop_gap_to_open_face_m) {
            log::info("disc {} is {} m from the {} face at t = {} s: run stopped", i, gap,
                      lbm::face_name(2, axis, side), solver_.time_s());
            return true;
          }
        }
    return false;
  }

  void open_outputs() {
    const bool append = options_.restart.has_value();
    const double t = solver_.time_s();
    if (append)
      for (const char* f : {"particles.csv", "summary.csv", "snapshots.csv"})
        io::keep_rows_until(folder_.series(f), t);
    particles_csv_ = io::CsvWriter(folder_.series("particles.csv"),
                                   {"t_s", "id", "x_m", "y_m", "u_m_s", "v_m_s", "omega_rad_s", "fx_N", "fy_N"},
                                   append);
    summary_csv_ = io::CsvWriter(folder_.series("summary.csv"),
                                 {"t_s", "re_max", "kinetic_energy_J", "min_gap_m", "min_wall_gap_m",
                                  "mean_y_m", "max_overlap_ratio"},
                                 append);
    snapshots_csv_ = io::CsvWriter(folder_.series("snapshots.csv"), {"t_s", "index"}, append);
    fluid_pvd_ = io::PvdSeries(folder_.vtk("fluid.pvd"));
    particles_pvd_ = io::PvdSeries(folder_.vtk("particles.pvd"));
    fluid_pvd_.resume(t + (append ? 1e-12 : 0.0));
    particles_pvd_.resume(t + (append ? 1e-12 : 0.0));
  }

  void write_events() {
    const CoupledCase& c = plan_.setup;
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
    const CoupledCase& c = plan_.setup;
    const auto& P = solver_.dem().particles;
    const double t = solver_.time_s();
    double re_max = 0, kinetic = 0, mean_y = 0;
    double min_gap = std::numeric_limits<double>::quiet_NaN(), min_wall = min_gap;
    for (size_t i = 0; i < P.size(); ++i) {
      const Vec2 f = solver_.fluid_force_n()[i];
      particles_csv_.row({t, double(i), P.position[i].x(), P.position[i].y(), P.velocity[i].x(),
                          P.velocity[i].y(), P.angular_velocity[i], f.x(), f.y()});
      re_max = std::max(re_max, c.fluid_density_kg_m3 * P.velocity[i].norm() * 2 * P.radius[i] /
                                    c.viscosity_pa_s);
      kinetic += 0.5 * solver_.mass_kg(i) * P.velocity[i].squaredNorm();
      mean_y += P.position[i].y() / double(P.size());
      for (size_t j = i + 1; j < P.size(); ++j) {
        const double gap = (P.position[i] - P.position[j]).norm() - P.radius[i] - P.radius[j];
        if (!(gap >= min_gap)) min_gap = gap;
      }
      for (const auto& w : solver_.dem().walls) {
        const double gap = (P.position[i] - w.origin).dot(w.normal) - P.radius[i];
        if (!(gap >= min_wall)) min_wall = gap;
      }
    }
    summary_csv_.row({t, re_max, kinetic, min_gap, min_wall, mean_y, solver_.max_overlap_ratio()});
  }

  void write_fields(uint64_t index) {
    char name[64];
    std::snprintf(name, sizeof name, "fluid_%05llu.vti", (unsigned long long)index);
    io::write_vti(folder_.vtk(name), fluid_to_image(solver_));
    fluid_pvd_.add(solver_.time_s(), folder_.vtk(name));
    std::snprintf(name, sizeof name, "particles_%05llu.vtp", (unsigned long long)index);
    io::write_vtp(folder_.vtk(name), discs_to_polydata(solver_));
    particles_pvd_.add(solver_.time_s(), folder_.vtk(name));
  }

  // Thesis snapshot times (Fig. 4.9, 4.13-4.23): the particles as CSV for figures/plot.py and the
  // fluid as .vti.
  void write_snapshot(uint64_t index) {
    const auto& P = solver_.dem().particles;
    char name[64];
    std::snprintf(name, sizeof name, "snapshot_%04llu.csv", (unsigned long long)index);
    io::CsvWriter csv(folder_.series(name), {"id", "x_m", "y_m", "r_m", "u_m_s", "v_m_s"});
    for (size_t i = 0; i < P.size(); ++i)
      csv.row({double(i), P.position[i].x(), P.position[i].y(), P.radius[i], P.velocity[i].x(),
               P.velocity[i].y()});
    std::snprintf(name, sizeof name, "snapshot_%04llu.vti", (unsigned long long)index);
    io::write_vti(folder_.vtk(name), fluid_to_image(solver_));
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
    last_checkpoint_s_ = solver_.time_s();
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
    last_checkpoint_s_ = solver_.time_s();
    log::info("restarted from {} at t = {} s (step {})", in.file().string(), solver_.time_s(),
              solver_.steps());
  }

  void write_timing(double wall_s) {
    io::CsvWriter csv(folder_.series("timing.csv"), {"section", "seconds", "share"});
    double parts = 0;
    for (const char* s : {"lbm", "ibm", "dem"}) parts += solver_.timers().total(s);
    const double output = output_timers_.total("output");
    for (const char* s : {"lbm", "ibm", "dem"}) {
      const double v = solver_.timers().total(s);
      csv.row_text({s, format("{}", v), format("{}", v / wall_s)});
      log::info("time in {}: {} s ({}% of {} s)", s, v, 100 * v / wall_s, wall_s);
    }
    csv.row_text({"output", format("{}", output), format("{}", output / wall_s)});
    csv.row_text({"total", format("{}", wall_s), "1"});
    log::info("time in output: {} s; LBM + IBM + DEM = {} s", output, parts);
  }

  const RunPlan& plan_;
  const RunOptions& options_;
  io::RunFolder folder_;
  CoupledSolver solver_;
  OutputCounters counters_;
  io::CsvWriter particles_csv_, summary_csv_, snapshots_csv_;
  io::PvdSeries fluid_pvd_, particles_pvd_;
  SectionTimers output_timers_;
  double last_checkpoint_s_ = 0;
};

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
      p.overrides.insert(p.overrides.end(), options.overrides.begin(), options.overrides.end());
      p.dir = options.out_dir / p.name;
      plans.push_back(std::move(p));
    }
    if (plans.empty()) throw InputError("run.select", select, "the name of one of the [[runs]]");
  }
  if (options.restart && plans.size() != 1)
    throw InputError("--restart", options.restart->string(),
                     "a checkpoint of one run: add --set run.select=NAME");
  for (RunPlan& p : plans) {
    p.config.emplace(Config::load(options.case_file, options.quick, p.overrides));
    read_run_list(*p.config);
    p.setup = load_case(*p.config, p.name);
    p.config->finish();
  }
  read_run_list(top);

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
  records.reserve(plans.size());
  for (const RunPlan& p : plans) {
    CoupledRun run(p, options);
    records.push_back(run.run());
    validate(p.setup, records.back(), entries > 0 ? p.name + ": " : "", table);
  }
  std::vector<const CoupledCase*> case_ptrs;
  std::vector<const RunRecord*> record_ptrs;
  for (size_t r = 0; r < plans.size(); ++r) {
    case_ptrs.push_back(&plans[r].setup);
    record_ptrs.push_back(&records[r]);
  }
  validate_across_runs(case_ptrs, record_ptrs, table);
  if (top_folder) {
    log::open_file(options.out_dir / "log.txt");
    table.write(top_folder->validation());
  }
  table.log_summary();
  return options.strict && table.any_failed() ? 3 : 0;
}

}  // namespace pfdem::ch4
