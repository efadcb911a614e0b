// ch3_dns_dem — DNS of the turbulent square duct at Re_τ = 300 (thesis ch. 3, §3.1–3.2).
// The loop reads like the algorithm: build the duct → initial field (or restart) →
// { fractional step (Eq. 3.2–3.3); sample statistics; history, snapshots, checkpoint } →
// statistics and validation table. Cases: see --list. `--device gpu` runs the loop's steps and
// statistics on the GPU (src/gpu); set-up, checkpoints and outputs stay on the host.
#include <CLI/CLI.hpp>

#include <cmath>
#include <memory>

#include "duct_case.hpp"
#include "gpu/gpu_dns.hpp"
#include "mms.hpp"
#include "output.hpp"
#include "pfdem/core/checkpoint.hpp"
#include "pfdem/core/cli.hpp"
#include "pfdem/core/config.hpp"
#include "pfdem/core/errors.hpp"
#include "pfdem/core/log.hpp"
#include "pfdem/core/progress.hpp"
#include "pfdem/core/timer.hpp"

using namespace pfdem;
using namespace pfdem::ch3;

namespace {

constexpr const char* kCheckpointTag = "pfdem-ch3-duct-v1";

io::RunFolder open_folder(const RunOptions& opt) {
  const auto mode = opt.restart     ? io::RunFolder::Mode::resume
                    : opt.overwrite ? io::RunFolder::Mode::overwrite
                                    : io::RunFolder::Mode::fresh;
  return io::RunFolder(opt.out_dir, mode);
}

int finish(const io::RunFolder& folder, const io::ValidationTable& validation, bool strict) {
  validation.write(folder.validation());
  validation.log_summary();
  return strict && validation.any_failed() ? 3 : 0;
}

// Fig. 3.1: errors of the convective and divergence operators on a sequence of meshes.
int run_mms(const Config& cfg, const RunOptions& opt) {
  const auto meshes = cfg.reals("mms.meshes", std::vector<double>{8, 16, 32, 64, 128},
                                Bounds::closed(4, 1024));
  MmsField field;
  field.length = cfg.real("mms.length", 1.0, Bounds::positive());
  field.amplitude = cfg.real("mms.amplitude", 1.0, Bounds::positive());
  cfg.finish();
  io::RunFolder folder = open_folder(opt);
  folder.write_case(cfg.resolved_toml());
  const Threads threads(opt.threads);
  std::vector<MmsPoint> points;
  for (double n : meshes) {
    points.push_back(mms_errors(int(n), field, threads));
    log::info("MMS n = {}: convection error {}, divergence {}", int(n), points.back().convection,
              points.back().divergence);
  }
  io::ValidationTable validation;
  write_mms(folder, points, validation);
  return finish(folder, validation, opt.strict);
}

void save_checkpoint(const io::RunFolder& folder, const FractionalStep& dns,
                     const DuctStatistics& stats, const DuctOutput& out) {
  CheckpointWriter w;
  w.put_string(kCheckpointTag);
  dns.save(w);
  stats.save(w);
  w.put<int>(out.snapshots_written());
  w.commit(folder.checkpoint_dir() / "latest.chk");
}

// Thesis §3.2.2: turbulent duct flow driven by −dp/dx = 4u_τ²/h.
int run_duct(const Config& cfg, const RunOptions& opt, bool on_gpu) {
  const DuctCase c = read_duct_case(cfg);
  cfg.finish();
  if (on_gpu) require_gpu();  // exit 2 before anything is written
  io::RunFolder folder = open_folder(opt);
  folder.write_case(cfg.resolved_toml());
  const Grid& g = c.grid;
  log::info("duct {} x {} x {} cells on {} x {} x {} m, Re_tau = {}, u_tau = {} m/s, "
            "turnover h/(2u_tau) = {} s, {} threads, device {}",
            g.nx, g.ny, g.nz, g.lx, g.ly, g.lz, c.re_tau, c.u_tau, c.turnover(), opt.threads,
            on_gpu ? "gpu" : "cpu");

  FractionalStep dns(g, c.flow, c.time, opt.threads, c.fftw_planner);
  DuctStatistics stats(g, c.flow.nu, c.probes);
  double restart_time = -1;
  int snapshots = 0;
  if (opt.restart) {
    CheckpointReader in(*opt.restart);
    if (in.get_string() != kCheckpointTag)
      throw InputError("--restart", opt.restart->string(), "a ch3 duct checkpoint");
    dns.load(in);
    stats.load(in);
    snapshots = in.get<int>();
    restart_time = dns.time();
    log::info("restarted at step {}, t = {} s ({} statistics samples)", dns.step(), dns.time(),
              stats.samples());
  } else {
    set_laminar_with_perturbation(g, dns.velocity(), c.initial_bulk_velocity, c.perturbation,
                                  dns.threads());
    dns.start();
  }
  DuctOutput out(folder, c, restart_time);
  if (opt.restart) out.set_snapshot_index(snapshots);
  if (!opt.restart) out.history(dns);

  // The GPU holds the state from here on; the host copy `dns` is refreshed for outputs.
  std::unique_ptr<GpuDns> gpu;
  if (on_gpu) {
    gpu = std::make_unique<GpuDns>(dns, stats);
    log::info("GPU state: {} MB on the device", gpu->device_bytes() / 1000000);
  }
  auto time = [&] { return gpu ? gpu->time() : dns.time(); };
  auto step = [&] { return gpu ? gpu->step() : dns.step(); };
  auto to_host = [&] {
    if (!gpu) return;
    gpu->download(dns);
    gpu->download(stats);
  };

  install_stop_handlers();
  Progress progress("ch3 duct", c.end_time);
  SectionTimers timers;
  double next_snapshot =
      c.snapshot_interval > 0 ? c.snapshot_interval * std::floor(time() / c.snapshot_interval + 1)
                              : INFINITY;
  if (!opt.restart && c.snapshot_interval > 0) out.snapshot(dns);
  const long long first_step = step();
  Stopwatch wall;
  bool wall_limit = false;
  while (time() < c.end_time && !stop_requested() &&
         (c.max_steps == 0 || step() - first_step < c.max_steps)) {
    if (c.max_wall_s > 0 && wall.seconds() >= c.max_wall_s) {
      wall_limit = true;
      break;
    }
    {
      ScopedTimer t(timers, "fractional step");
      // Eq. 3.2 (one-leg, self-adaptive Δt) + Eq. 3.3 (projection)
      if (gpu) gpu->advance(); else dns.advance();
    }
    ScopedTimer t(timers, "statistics and output");
    if (time() >= c.stats_start && step() % c.stats_every == 0) {
      if (gpu) gpu->sample_statistics(); else stats.sample(dns.velocity(), dns.threads());
    }
    if (step() % c.history_every == 0) {
      if (gpu) out.history(gpu->history()); else out.history(dns);
    }
    if (time() >= next_snapshot) {
      to_host();
      out.snapshot(dns);
      next_snapshot += c.snapshot_interval;
    }
    if (step() % c.checkpoint_every == 0) {
      to_host();
      save_checkpoint(folder, dns, stats, out);
    }
    progress.update(step(), time());
  }
  to_host();
  progress.finish(dns.step(), dns.time());
  save_checkpoint(folder, dns, stats, out);
  const long long steps = dns.step() - first_step;
  log::info("{} steps in {} s: {} s/step ({} in the fractional step)", steps, wall.seconds(),
            steps ? wall.seconds() / double(steps) : 0.0,
            steps ? timers.total("fractional step") / double(steps) : 0.0);
  if (wall_limit)
    log::info("wall-clock limit time.max_wall_s = {} s reached at t = {} s; continue with "
              "--restart {}", c.max_wall_s, dns.time(), folder.checkpoint_dir().string());
  if (stop_requested()) {
    log::warn("stopped by signal at t = {} s; continue with --restart {}", dns.time(),
              folder.checkpoint_dir().string());
    return 0;
  }
  out.statistics(stats, dns);
  io::ValidationTable validation;
  validate_duct(c, stats, out, dns, validation);
  validation.info("time per step", steps ? timers.total("fractional step") / double(steps) : 0.0,
                  NAN, "s",
                  on_gpu ? std::string("GPU") : "this machine, " + std::to_string(opt.threads) + " threads");
  return finish(folder, validation, opt.strict);
}

}  // namespace

int main(int argc, char** argv) {
  return run_guarded([&] {
    std::string device = "cpu";
    const auto opt = parse_command_line(argc, argv, "ch3_dns_dem", PFDEM_CH3_CASES_DIR,
                                        [&](CLI::App& app) {
                                          app.add_option("--device", device,
                                                         "Where the DNS steps run: cpu or gpu (CUDA)")
                                              ->check(CLI::IsMember({"cpu", "gpu"}));
                                        });
    if (!opt) return 0;
    const Config cfg = Config::load(opt->case_file, opt->quick, opt->overrides);
    const std::string study = cfg.choice("study.kind", "duct", {"duct", "mms"});
    return study == "mms" ? run_mms(cfg, *opt) : run_duct(cfg, *opt, device == "gpu");
  });
}
