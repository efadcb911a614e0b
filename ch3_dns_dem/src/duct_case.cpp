#include "duct_case.hpp"

#include <cmath>

#include "pfdem/core/config.hpp"
#include "pfdem/core/errors.hpp"

namespace pfdem::ch3 {

DuctCase read_duct_case(const Config& cfg) {
  DuctCase c;
  const double nu = cfg.real("fluid.viscosity", Bounds::positive());
  c.density = cfg.real("fluid.density", 1000.0, Bounds::positive());
  const double side = cfg.real("duct.side", Bounds::positive());
  const double length = cfg.real("duct.length", Bounds::positive());
  c.re_tau = cfg.real("duct.re_tau", Bounds::positive());
  const auto nx = cfg.integer("grid.nx", Bounds::closed(4, 1e5));
  const auto ny = cfg.integer("grid.ny", Bounds::closed(4, 1e5));
  const auto nz = cfg.integer("grid.nz", Bounds::closed(4, 1e5));
  if (nx % 2 != 0) throw InputError("grid.nx", std::to_string(nx), "an even number of cells");
  c.grid = Grid(int(nx), int(ny), int(nz), length, side, side);
  c.u_tau = c.re_tau * nu / side;
  // Force balance on the duct: −dp/dx · h² = τ_w · 4h  ⇒  −dp/dx/ρ = 4u_τ²/h.
  c.flow = {nu, 4.0 * c.u_tau * c.u_tau / side};

  c.time.safety = cfg.real("time.safety", 0.8, {0.0, 1.0, true, false});
  c.time.max_growth = cfg.real("time.max_growth", 1.1, Bounds::closed(1.0, 2.0));
  c.time.dt_max = cfg.real("time.dt_max", 1.0, Bounds::positive());
  c.time.dt_fixed = cfg.real("time.dt_fixed", 0.0, Bounds::non_negative());
  c.end_time = cfg.real("time.end_time", Bounds::positive());
  c.max_steps = cfg.integer("time.max_steps", 0, Bounds::non_negative());
  c.max_wall_s = cfg.real("time.max_wall_s", 0.0, Bounds::non_negative());
  c.fftw_planner = cfg.choice("time.fftw_planner", "estimate", {"estimate", "measure"});

  c.initial_bulk_velocity =
      cfg.real("initial.bulk_velocity_over_u_tau", Bounds::positive()) * c.u_tau;
  c.perturbation.amplitude = cfg.real("initial.perturbation", 0.2, Bounds::non_negative());
  c.perturbation.modes = int(cfg.integer("initial.modes", 16, Bounds::closed(0, 1000)));
  c.perturbation.max_wavenumber_x =
      int(cfg.integer("initial.max_wavenumber_x", 8, Bounds::closed(1, 1000)));
  c.perturbation.seed = uint64_t(cfg.integer("initial.seed", 1, Bounds::non_negative()));

  c.stats_start = cfg.real("statistics.start_time", Bounds::non_negative());
  c.stats_every = int(cfg.integer("statistics.every", 10, Bounds::closed(1, 1e9)));
  const auto probes = cfg.reals("statistics.probes_yz",
                                {0.05, 0.05, 0.05, 0.2, 0.05, 0.5, 0.2, 0.05, 0.2, 0.2, 0.2, 0.5,
                                 0.5, 0.05, 0.5, 0.2, 0.5, 0.5},
                                Bounds::closed(0.0, 1.0));
  if (probes.size() % 2 != 0)
    throw InputError("statistics.probes_yz", std::to_string(probes.size()) + " values",
                     "pairs y/h, z/h");
  for (size_t p = 0; p + 1 < probes.size(); p += 2) c.probes.push_back({probes[p], probes[p + 1]});
  c.profile_z = cfg.reals("statistics.profile_z", {0.1, 0.2, 0.3, 0.4, 0.5},
                          Bounds::closed(0.0, 0.5));

  c.history_every = int(cfg.integer("output.history_every", 10, Bounds::closed(1, 1e9)));
  c.snapshot_interval = cfg.real("output.snapshot_interval", 0.0, Bounds::non_negative());
  c.checkpoint_every = int(cfg.integer("output.checkpoint_every", 1000, Bounds::closed(1, 1e9)));
  c.compare_with_reference = cfg.boolean("validation.compare_with_reference", true);
  return c;
}

}  // namespace pfdem::ch3
