#include "die_filling_run.hpp"

#include <algorithm>
#include <cmath>

#include "die_filling_case.hpp"
#include "energy_check.hpp"
#include "gpu/gpu_dem.hpp"
#include "pfdem/core/checkpoint.hpp"
#include "pfdem/core/errors.hpp"
#include "pfdem/core/log.hpp"
#include "pfdem/core/progress.hpp"
#include "pfdem/dem/particle_output.hpp"
#include "pfdem/io/run_folder.hpp"
#include "pfdem/io/table.hpp"
#include "pfdem/io/vtk.hpp"
#include "speedup.hpp"

namespace pfdem::ch2 {

namespace {

// Counters of the outputs already written; stored in the checkpoint so a restart continues them.
struct RunProgress {
  uint64_t next_snapshot = 0;
  uint64_t next_series = 0;
  uint64_t next_moment = 0;
};

// Where a restarted run continues in a list of event times (snapshots, speed-up moments), which
// may differ from the checkpointed run's list (one more moment after its end, say): events before
// the restart time t are past, those after it are to come, and one at t itself was done if the
// checkpointed run's counter `stored` says so.
uint64_t resume_index(const std::vector<double>& times, uint64_t stored, double t, double half_step) {
  const auto before = uint64_t(std::lower_bound(times.begin(), times.end(), t - half_step) - times.begin());
  const auto up_to = uint64_t(std::upper_bound(times.begin(), times.end(), t + half_step) - times.begin());
  return std::max(before, std::min(stored, up_to));
}

template <int Dim>
class DieFillingRun {
 public:
  DieFillingRun(const RunOptions& options, const ChapterOptions& chapter, const Config& config)
      : options_(options),
        chapter_(chapter),
        config_(config),
        case_(load_and_check(config)),
        folder_(options.out_dir, options.restart ? io::RunFolder::Mode::resume
                                 : options.overwrite ? io::RunFolder::Mode::overwrite
                                                     : io::RunFolder::Mode::fresh),
        pool_(chapter.simulator == Simulator::cpu ? 1 : options.threads) {
    if (chapter_.bench_steps > 0) {
      case_.speedup_steps = chapter_.bench_steps;
      if (case_.speedup_moments_s.empty())
        throw InputError("--bench", std::to_string(chapter_.bench_steps),
                         "a case with speedup.moments");
    }
  }

  int run() {
    auto& s = case_.system;
    if (options_.restart) {
      restore(*options_.restart);
    } else {
      fill(case_);
    }
    s.initialize(pool_);  // validates the set-up (InputError) before anything is written
    folder_.write_case(config_.resolved_toml());
    log::info("{} {}D: {} particles, {} walls, Δt = {} s, simulator {} ({} thread(s)), output in {}",
              options_.case_name, Dim, s.particles.size(), s.walls.size(), s.settings.time_step_s,
              simulator_names()[size_t(chapter_.simulator)], pool_.size(), folder_.root().string());
    // The GPU simulator holds the state from here on; `s` receives copies at output times.
    if (chapter_.simulator == Simulator::gpu) {
      gpu_ = std::make_unique<GpuDem<Dim>>(s);
      log::info("gpu: {} MB of device memory, {} bytes per particle (lists and histories included)",
                double(gpu_->device_bytes()) / 1e6, double(gpu_->device_bytes()) / double(s.particles.size()));
    }
    counters_ = s.counters();
    open_outputs();
    if (!options_.restart) write_events();  // t = 0 state

    Progress progress(options_.case_name, case_.end_time_s);
    long long since_checkpoint = 0;
    while (s.time_s < case_.end_time_s - 0.5 * s.settings.time_step_s) {
      s.settings.damping_rate_1_s = s.time_s < case_.fill_until_s ? case_.fill_damping_1_s : case_.damping_1_s;
      const long long steps = std::min(steps_to_next_event(), case_.checkpoint_every - since_checkpoint);
      try {
        if (gpu_) {
          gpu_->set_damping(s.settings.damping_rate_1_s);
          gpu_->advance(steps);
          gpu_->download_particles(s);
          counters_ = gpu_->counters();
        } else {
          s.advance(steps, pool_);
          counters_ = s.counters();
        }
      } catch (const RuntimeFailure& e) {
        throw RuntimeFailure(std::string(e.what()) + "; last good checkpoint: " +
                             (folder_.checkpoint_dir() / "latest.chk").string());
      }
      since_checkpoint += steps;
      max_overlap_ = std::max(max_overlap_, counters_.max_overlap_ratio);
      write_events();
      progress.update(s.step, s.time_s);
      if (since_checkpoint >= case_.checkpoint_every || stop_requested()) {
        write_checkpoint();
        since_checkpoint = 0;
      }
      if (stop_requested())
        throw RuntimeFailure(format("interrupted at t = {} s (step {}); checkpoint written, continue "
                                    "with --restart {}", s.time_s, s.step,
                                    folder_.checkpoint_dir().string()));
    }
    progress.finish(s.step, s.time_s);
    write_checkpoint();
    if (!speedup_rows_.empty()) write_speedup_csv(folder_.series("speedup.csv").string(), speedup_rows_);
    return validate();
  }

 private:
  // Reads the whole case and rejects unknown keys before anything is written to disk.
  static DieFillingCase<Dim> load_and_check(const Config& config) {
    DieFillingCase<Dim> c = load_die_filling<Dim>(config);
    config.finish();
    return c;
  }

  long long steps_to_next_event() const {
    const auto& s = case_.system;
    double next = case_.end_time_s;
    if (progress_.next_snapshot < case_.snapshots_s.size())
      next = std::min(next, case_.snapshots_s[progress_.next_snapshot]);
    if (progress_.next_moment < case_.speedup_moments_s.size())
      next = std::min(next, case_.speedup_moments_s[progress_.next_moment]);
    next = std::min(next, double(progress_.next_series) * case_.series_every_s);
    if (s.time_s < case_.fill_until_s) next = std::min(next, case_.fill_until_s);
    const double steps = std::ceil((next - s.time_s) / s.settings.time_step_s - 1e-9);
    // Short chunks keep the progress line and SIGINT responsive.
    return std::clamp<long long>((long long)steps, 1, 5000);
  }

  void open_outputs() {
    std::vector<std::string> columns = {"t_s"};
    for (const auto& sp : case_.species) columns.push_back("mass_in_die_" + sp.name + "_kg");
    for (const auto& sp : case_.species) columns.push_back("mass_total_" + sp.name + "_kg");
    const bool append = options_.restart.has_value();
    if (append)
      for (const char* f : {"die_fill.csv", "history.csv", "snapshots.csv"})
        io::keep_rows_until(folder_.series(f), case_.system.time_s);
    die_fill_ = io::CsvWriter(folder_.series("die_fill.csv"), columns, append);
    history_ = io::CsvWriter(folder_.series("history.csv"),
                             {"t_s", "step", "kinetic_energy_J", "contacts", "wall_contacts",
                              "max_overlap_ratio", "rebuilds", "wall_time_s"},
                             append);
    snapshot_index_ = io::CsvWriter(folder_.series("snapshots.csv"), {"t_s", "index"}, append);
    particles_pvd_ = io::PvdSeries(folder_.vtk("particles.pvd"));
    walls_pvd_ = io::PvdSeries(folder_.vtk("walls.pvd"));
    if (append) {
      particles_pvd_.resume(case_.system.time_s);
      walls_pvd_.resume(case_.system.time_s);
    }
  }

  void write_events() {
    auto& s = case_.system;
    const double t = s.time_s + 1e-12;
    while (double(progress_.next_series) * case_.series_every_s <= t) {
      write_series();
      ++progress_.next_series;
    }
    while (progress_.next_snapshot < case_.snapshots_s.size() &&
           case_.snapshots_s[progress_.next_snapshot] <= t) {
      write_snapshot(progress_.next_snapshot++);
    }
    while (progress_.next_moment < case_.speedup_moments_s.size() &&
           case_.speedup_moments_s[progress_.next_moment] <= t) {
      ++progress_.next_moment;
      if (case_.speedup_steps > 0) {
        if (gpu_) gpu_->download_contacts(s);  // the CPU timings start from the same histories
        const long long cpu_steps = chapter_.bench_cpu_steps > 0 ? chapter_.bench_cpu_steps : case_.speedup_steps;
        speedup_rows_.push_back(measure_speedup<Dim>(s, counters_.contacts, case_.speedup_steps,
                                                     cpu_steps, std::max(options_.threads, 2),
                                                     gpu_unavailable_reason().empty()));
      }
    }
  }

  void write_series() {
    const auto& s = case_.system;
    const auto& P = s.particles;
    std::vector<double> in_die(case_.species.size(), 0.0), total(case_.species.size(), 0.0);
    double kinetic = 0;
    for (size_t i = 0; i < P.size(); ++i) {
      size_t k = 0;
      while (k < case_.species.size() && case_.species[k].species.type != P.type[i]) ++k;
      bool inside = true;
      for (int d = 0; d < Dim; ++d)
        inside &= P.position[i][d] >= case_.die_lo[d] && P.position[i][d] <= case_.die_hi[d];
      if (inside) in_die[k] += P.mass[i];
      total[k] += P.mass[i];
      kinetic += 0.5 * P.mass[i] * P.velocity[i].squaredNorm();
    }
    std::vector<double> row = {s.time_s};
    row.insert(row.end(), in_die.begin(), in_die.end());
    row.insert(row.end(), total.begin(), total.end());
    die_fill_.row(row);
    history_.row({s.time_s, double(s.step), kinetic, double(counters_.contacts),
                  double(counters_.wall_contacts), counters_.max_overlap_ratio,
                  double(counters_.rebuilds), wall_clock_.seconds()});
  }

  void write_snapshot(uint64_t index) {
    const auto& s = case_.system;
    char name[64];
    if (chapter_.bench_steps == 0) {
      std::snprintf(name, sizeof name, "particles_%04llu.vtp", (unsigned long long)index);
      io::write_vtp(folder_.vtk(name), dem::particles_to_polydata(s));
      particles_pvd_.add(s.time_s, folder_.vtk(name));
      std::snprintf(name, sizeof name, "walls_%04llu.vtu", (unsigned long long)index);
      io::write_vtu(folder_.vtk(name), dem::walls_to_grid(s));
      walls_pvd_.add(s.time_s, folder_.vtk(name));
    }
    // Plain-text copy for figures/plot.py (matplotlib reads it without VTK).
    std::snprintf(name, sizeof name, "snapshot_%04llu.csv", (unsigned long long)index);
    io::CsvWriter csv(folder_.series(name),
                      Dim == 2 ? std::vector<std::string>{"x_m", "y_m", "r_m", "type"}
                               : std::vector<std::string>{"x_m", "y_m", "z_m", "r_m", "type"});
    for (size_t i = 0; i < s.particles.size(); ++i) {
      std::vector<double> row;
      for (int d = 0; d < Dim; ++d) row.push_back(s.particles.position[i][d]);
      row.push_back(s.particles.radius[i]);
      row.push_back(s.particles.type[i]);
      csv.row(row);
    }
    // Finite walls at their current place, as x–y segments (3D rectangles: their four edges).
    std::snprintf(name, sizeof name, "walls_%04llu.csv", (unsigned long long)index);
    io::CsvWriter walls(folder_.series(name), {"x0_m", "y0_m", "x1_m", "y1_m"});
    const io::UnstructuredGrid grid = dem::walls_to_grid(s);
    for (size_t c = 0; c < grid.types.size(); ++c) {
      const int64_t begin = c == 0 ? 0 : grid.offsets[c - 1], end = grid.offsets[c];
      const int64_t corners = end - begin;
      for (int64_t e = 0; e < (corners == 2 ? 1 : corners); ++e) {
        const int64_t a = grid.connectivity[size_t(begin + e)];
        const int64_t b = grid.connectivity[size_t(begin + (e + 1) % corners)];
        walls.row({grid.points[size_t(3 * a)], grid.points[size_t(3 * a + 1)],
                   grid.points[size_t(3 * b)], grid.points[size_t(3 * b + 1)]});
      }
    }
    snapshot_index_.row({s.time_s, double(index)});
    log::info("snapshot {} at t = {} s", index, s.time_s);
  }

  void write_checkpoint() {
    CheckpointWriter out;
    out.put_string(options_.case_name);
    out.put<int>(Dim);
    out.put(progress_);
    out.put(max_overlap_);
    if (gpu_) gpu_->download_contacts(case_.system);
    case_.system.save(out);
    out.put_vector(speedup_rows_);  // a restarted run's speedup.csv keeps the earlier moments
    out.commit(folder_.checkpoint_dir() / "latest.chk");
  }

  void restore(const std::filesystem::path& from) {
    CheckpointReader in(from);
    const std::string name = in.get_string();
    const int dim = in.get<int>();
    if (name != options_.case_name || dim != Dim)
      throw InputError("--restart", from.string(),
                       format("a checkpoint of case {} ({}D); this one is {} ({}D)",
                              options_.case_name, Dim, name, dim));
    progress_ = in.get<RunProgress>();
    max_overlap_ = in.get<double>();
    case_.system.load(in);
    if (!in.at_end()) speedup_rows_ = in.get_vector<SpeedupRow>();  // (absent before 2026-12-13)
    case_.system.settings.time_step_s = case_.safety * case_.system.rayleigh_time_step();
    const double t = case_.system.time_s, half_step = 0.5 * case_.system.settings.time_step_s;
    progress_.next_snapshot = resume_index(case_.snapshots_s, progress_.next_snapshot, t, half_step);
    progress_.next_moment = resume_index(case_.speedup_moments_s, progress_.next_moment, t, half_step);
    log::info("restarted from {} at t = {} s (step {})", in.file().string(), case_.system.time_s,
              case_.system.step);
  }

  int validate() {
    io::ValidationTable table;
    const auto& s = case_.system;
    // Δt of the thesis parameters (the case without --quick), Tables 2.2 / 2.5.
    const Config full = Config::load(options_.case_file, false, {});
    const double dt_full = case_time_step(full);
    const double dt_thesis = Dim == 2 ? 7.6283e-9 : 5.1134e-9;
    table.check_relative(Dim == 2 ? "time step, Table 2.2 parameters" : "time step, Table 2.5 parameters",
                         dt_full, dt_thesis, 1e-3, "s",
                         Dim == 2 ? "Table 2.2 (safety 0.1 x Eq. 2.13)" : "Table 2.5 (safety 0.05 x Eq. 2.13)");
    table.info("time step of this run", s.settings.time_step_s, dt_full, "s", "Eq. 2.13 x dem.safety");
    const auto& sp = case_.species.front();
    const EnergyCheck e = elastic_box_energy<Dim>(s.materials[size_t(sp.species.material)],
                                                  sp.species.radius_m, sp.species.density_kg_m3,
                                                  Dim == 2 ? 300 : 1000, 20000);
    table.check("energy drift, elastic frictionless box", e.max_relative_drift, 0.0, 1e-3,
                e.max_relative_drift < 1e-3, "relative", "energy conservation of Eq. 2.8-2.12 + Hertz");
    if (gpu_) {
      const EnergyCheck g = elastic_box_energy<Dim>(s.materials[size_t(sp.species.material)],
                                                    sp.species.radius_m, sp.species.density_kg_m3,
                                                    Dim == 2 ? 300 : 1000, 20000, true);
      table.check("energy drift, elastic frictionless box (gpu)", g.max_relative_drift, 0.0, 1e-3,
                  g.max_relative_drift < 1e-3, "relative", "energy conservation on the GPU");
    }
    table.check("maximum overlap / radius", max_overlap_, 0.0, s.settings.max_overlap_fraction,
                max_overlap_ <= s.settings.max_overlap_fraction, "-", "DESIGN 5.1 overlap check");
    double die_mass = 0, total = 0;
    for (size_t i = 0; i < s.particles.size(); ++i) {
      bool inside = true;
      for (int d = 0; d < Dim; ++d)
        inside &= s.particles.position[i][d] >= case_.die_lo[d] && s.particles.position[i][d] <= case_.die_hi[d];
      if (inside) die_mass += s.particles.mass[i];
      total += s.particles.mass[i];
    }
    table.info("mass fraction in the die at the end", die_mass / total, NAN, "-",
               Dim == 2 ? "Fig. 2.9 (no number in the thesis)" : "Fig. 2.10 (no number in the thesis)");
    table.write(folder_.validation());
    table.log_summary();
    log::info("outputs: {} (ParaView: open vtk/particles.pvd and vtk/walls.pvd; figures: /usr/bin/python3 "
              "ch2_gpu_dem/figures/plot.py {})", folder_.root().string(), folder_.root().string());
    return options_.strict && table.any_failed() ? 3 : 0;
  }

  const RunOptions& options_;
  ChapterOptions chapter_;
  const Config& config_;
  DieFillingCase<Dim> case_;
  io::RunFolder folder_;
  ThreadPool pool_;
  RunProgress progress_;
  double max_overlap_ = 0;
  io::CsvWriter die_fill_, history_, snapshot_index_;
  io::PvdSeries particles_pvd_, walls_pvd_;
  std::vector<SpeedupRow> speedup_rows_;
  std::unique_ptr<GpuDem<Dim>> gpu_;
  dem::DemCounters counters_;
  Stopwatch wall_clock_;
};

}  // namespace

template <int Dim>
int run_die_filling(const RunOptions& options, const ChapterOptions& chapter, const Config& config) {
  return DieFillingRun<Dim>(options, chapter, config).run();
}

template int run_die_filling<2>(const RunOptions&, const ChapterOptions&, const Config&);
template int run_die_filling<3>(const RunOptions&, const ChapterOptions&, const Config&);

}  // namespace pfdem::ch2
