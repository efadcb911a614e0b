#include "speedup.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "gpu/gpu_dem.hpp"
#include "pfdem/core/log.hpp"
#include "pfdem/core/timer.hpp"
#include "pfdem/io/table.hpp"

namespace pfdem::ch2 {

template <int Dim>
SpeedupRow measure_speedup(const dem::DemSystem<Dim>& state, size_t contacts, long long steps,
                           long long cpu_steps, int threads, bool with_gpu) {
  SpeedupRow row;
  row.moment_s = state.time_s;
  row.steps = steps;
  row.cpu_steps = cpu_steps;
  row.particles = state.particles.size();
  row.contacts = contacts;
  row.threads = threads;
  size_t listed_pairs = 0;  // the step's work beside the contacts: every listed pair is tested
  auto time_one = [&](int n_threads, double& wall, double& motion) {
    dem::DemSystem<Dim> copy = state;
    copy.timers = {};
    ThreadPool pool(n_threads);
    copy.initialize(pool);
    Stopwatch watch;
    copy.advance(cpu_steps, pool);
    wall = watch.seconds();
    motion = copy.timers.total("motion");
    listed_pairs = copy.counters().listed_pairs;
  };
  time_one(1, row.cpu_wall_s, row.cpu_motion_s);
  time_one(threads, row.cpu_mt_wall_s, row.cpu_mt_motion_s);
  long long gpu_rebuilds = 0;  // within the timed GPU steps, and their device time (log only)
  double gpu_rebuild_s = 0;
  if (with_gpu) {
    GpuDem<Dim> gpu(state);  // upload, first rebuild and graph capture are not timed
    const long long rebuilds_before = gpu.counters().rebuilds;
    Stopwatch watch;
    gpu.advance(steps);
    row.gpu_wall_s = watch.seconds();
    gpu_rebuilds = gpu.counters().rebuilds - rebuilds_before;
    gpu_rebuild_s = gpu.rebuild_seconds();
    row.gpu_motion_s = gpu.time_motion(steps);
    gpu.advance_profiled(16);  // the kernels Nsight Compute looks at (profile stage), untimed
    row.gpu_bytes = gpu.device_bytes();
    row.gpu = true;
  }
  log::info("speed-up at t = {} s ({} contacts, {} listed pairs): cpu {} s and cpu-mt ({} threads) "
            "{} s for {} steps{}", row.moment_s, contacts, listed_pairs, row.cpu_wall_s, threads,
            row.cpu_mt_wall_s, cpu_steps,
            row.gpu ? format(", gpu {} s for {} steps, {} s of it in {} rebuilds ({} bytes of GPU "
                             "memory)", row.gpu_wall_s, steps, gpu_rebuild_s, gpu_rebuilds,
                             row.gpu_bytes)
                    : std::string());
  return row;
}

void write_speedup_csv(const std::string& file, const std::vector<SpeedupRow>& rows) {
  std::vector<std::string> columns = {
      "moment_s", "steps", "cpu_steps", "particles", "contacts", "cpu_wall_s", "cpu_mt_wall_s",
      "cpu_mt_threads", "ratio_percent", "speedup_cpu_mt", "motion_speedup_cpu_mt",
      "cpu_particle_steps_per_s", "cpu_mt_particle_steps_per_s"};
  // GPU columns when any row has a GPU timing (a GPU run continued on a machine without one
  // keeps its earlier rows; its own rows have NaN there).
  const bool gpu = std::any_of(rows.begin(), rows.end(), [](const SpeedupRow& r) { return r.gpu; });
  constexpr const char* gpu_columns[] = {"gpu_wall_s", "speedup_gpu", "motion_speedup_gpu",
                                          "gpu_particle_steps_per_s", "gpu_bytes_per_particle"};
  if (gpu) columns.insert(columns.end(), std::begin(gpu_columns), std::end(gpu_columns));
  io::CsvWriter csv(file, columns);
  for (const auto& r : rows) {
    const double cpu_work = double(r.cpu_steps) * double(r.particles);
    // Ratio as the thesis's Table 2.3: (serial − other) / other, in %.
    std::vector<double> row = {
        r.moment_s, double(r.steps), double(r.cpu_steps), double(r.particles), double(r.contacts),
        r.cpu_wall_s, r.cpu_mt_wall_s, double(r.threads),
        100.0 * (r.cpu_wall_s - r.cpu_mt_wall_s) / r.cpu_mt_wall_s, r.cpu_wall_s / r.cpu_mt_wall_s,
        r.cpu_motion_s / r.cpu_mt_motion_s, cpu_work / r.cpu_wall_s, cpu_work / r.cpu_mt_wall_s};
    if (gpu && !r.gpu) row.insert(row.end(), std::size(gpu_columns), std::nan(""));
    if (r.gpu) {
      const double per_step_cpu = r.cpu_wall_s / double(r.cpu_steps);
      const double per_step_gpu = r.gpu_wall_s / double(r.steps);
      row.insert(row.end(), {r.gpu_wall_s, per_step_cpu / per_step_gpu,
                             (r.cpu_motion_s / double(r.cpu_steps)) / (r.gpu_motion_s / double(r.steps)),
                             double(r.steps) * double(r.particles) / r.gpu_wall_s,
                             double(r.gpu_bytes) / double(r.particles)});
    }
    csv.row(row);
    log::info("t = {} s: cpu {} s/step, cpu-mt x{}{}", r.moment_s, r.cpu_wall_s / double(r.cpu_steps),
              r.cpu_wall_s / r.cpu_mt_wall_s,
              r.gpu ? format(", gpu {} s/step, speed-up x{}, {} particle-steps/s",
                           r.gpu_wall_s / double(r.steps),
                           (r.cpu_wall_s / double(r.cpu_steps)) / (r.gpu_wall_s / double(r.steps)),
                           double(r.steps) * double(r.particles) / r.gpu_wall_s)
                  : std::string());
  }
}

template SpeedupRow measure_speedup<2>(const dem::DemSystem<2>&, size_t, long long, long long, int, bool);
template SpeedupRow measure_speedup<3>(const dem::DemSystem<3>&, size_t, long long, long long, int, bool);

}  // namespace pfdem::ch2
