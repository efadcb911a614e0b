#include "die_filling_case.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "pfdem/core/errors.hpp"
#include "pfdem/core/log.hpp"
#include "pfdem/core/units.hpp"
#include "pfdem/dem/material_config.hpp"

namespace pfdem::ch2 {

namespace {

template <int Dim>
Vec<Dim> vec(const Config& c, const std::string& key) {
  const auto v = c.reals(key, size_t(Dim));
  Vec<Dim> out;
  for (int d = 0; d < Dim; ++d) out[d] = v[size_t(d)];
  return out;
}

template <int Dim>
Vec<Dim> to_vec(const std::vector<double>& v) {
  Vec<Dim> out;
  for (int d = 0; d < Dim; ++d) out[d] = v[size_t(d)];
  return out;
}

template <int Dim>
dem::Wall<Dim> read_wall(const Config& c, const std::string& name, const dem::DemSystem<Dim>& s) {
  const std::string k = "walls." + name + ".";
  const std::string shape_keys = Dim == 2 ? "segment or plane" : "rectangle or plane";
  dem::Wall<Dim> w;
  const int material = s.material_index(c.string(k + "material", "wall"));
  if (c.has(k + "plane")) {
    const auto p = c.real_rows(k + "plane", size_t(Dim), 2);
    w = dem::make_plane<Dim>(name, to_vec<Dim>(p[0]), to_vec<Dim>(p[1]), material);
  } else if constexpr (Dim == 2) {
    if (!c.has(k + "segment")) throw InputError(k + "segment", "(missing)", shape_keys);
    const auto p = c.real_rows(k + "segment", 2, 2);
    w = dem::make_segment(name, to_vec<2>(p[0]), to_vec<2>(p[1]), material);
  } else {
    if (!c.has(k + "rectangle")) throw InputError(k + "rectangle", "(missing)", shape_keys);
    const auto p = c.real_rows(k + "rectangle", 3, 3);  // corner, edge1, edge2
    w = dem::make_rectangle(name, to_vec<3>(p[0]), to_vec<3>(p[1]), to_vec<3>(p[2]), material);
  }
  w.velocity = to_vec<Dim>(c.reals(k + "velocity", std::vector<double>(size_t(Dim), 0.0)));
  w.move_start_s = c.real(k + "move_start", 0.0, Bounds::non_negative());
  w.removed_at_s = c.real(k + "removed_at", std::numeric_limits<double>::infinity(),
                          Bounds::non_negative());
  return w;
}

std::vector<double> sorted_times(const Config& c, const std::string& key) {
  auto t = c.reals(key, std::nullopt, Bounds::non_negative());
  std::sort(t.begin(), t.end());
  return t;
}

std::vector<SpeciesInfo> read_species(const Config& c) {
  std::vector<SpeciesInfo> out;
  for (const auto& name : c.table_keys("species")) {
    const std::string k = "species." + name + ".";
    SpeciesInfo s;
    s.name = name;
    s.species.type = int32_t(c.integer(k + "type", Bounds::closed(0, 1000)));
    s.species.count = size_t(c.integer(k + "count", Bounds::closed(0, 1e8)));
    s.species.radius_m = 0.5 * c.real(k + "diameter", Bounds::positive());
    s.species.density_kg_m3 = c.real(k + "density", Bounds::positive());
    out.push_back(s);
  }
  if (out.empty()) throw InputError("species", "(none)", "at least one [species.<name>] table");
  return out;
}

}  // namespace

int case_dimension(const Config& config) {
  if (!config.has("domain.lo")) throw InputError("domain.lo", "(missing)", "2 or 3 coordinates");
  const size_t n = config.reals("domain.lo").size();
  if (n != 2 && n != 3) throw InputError("domain.lo", std::to_string(n) + " values", "2 or 3 coordinates");
  return int(n);
}

template <int Dim>
DieFillingCase<Dim> load_die_filling(const Config& config) {
  DieFillingCase<Dim> c;
  auto& s = c.system;
  s.settings.domain_lo = vec<Dim>(config, "domain.lo");
  s.settings.domain_hi = vec<Dim>(config, "domain.hi");
  for (int d = 0; d < Dim; ++d)
    if (!(s.settings.domain_hi[d] > s.settings.domain_lo[d]))
      throw InputError("domain.hi", format("{}", s.settings.domain_hi[d]), "> domain.lo in every direction");
  s.settings.gravity = vec<Dim>(config, "domain.gravity");

  for (const auto& name : config.table_keys("materials")) s.materials.push_back(dem::read_material(config, name));
  c.species = read_species(config);
  for (auto& sp : c.species)
    sp.species.material = s.material_index(config.string("species." + sp.name + ".material"));

  c.fill_lo = vec<Dim>(config, "fill.lo");
  c.fill_hi = vec<Dim>(config, "fill.hi");
  c.seed = uint64_t(config.integer("fill.seed", 2014, Bounds::non_negative()));
  c.fill_damping_1_s = config.real("fill.damping", 0.0, Bounds::non_negative());
  c.fill_until_s = config.real("fill.until", 0.0, Bounds::non_negative());
  c.die_lo = vec<Dim>(config, "die.lo");
  c.die_hi = vec<Dim>(config, "die.hi");

  for (const auto& name : config.table_keys("walls")) s.walls.push_back(read_wall<Dim>(config, name, s));

  s.model = dem::make_contact_model(
      config.choice("dem.contact", "hertz-mindlin", dem::contact_model_names()));
  c.safety = config.real("dem.safety", 0.1, Bounds{0.0, 1.0, true, false});
  c.damping_1_s = config.real("dem.damping", 0.0, Bounds::non_negative());
  s.settings.tolerance_m = config.real("dem.tolerance", Bounds::positive());
  s.settings.rebuild_distance_m = config.real("dem.rebuild_distance", Bounds::positive());
  s.settings.box_size_m = config.real("dem.box_size", 0.0, Bounds::non_negative());
  s.settings.max_overlap_fraction = config.real("dem.max_overlap", 0.1, Bounds{0.0, 1.0, true, false});
  // The CPU simulators store the particles in spatial order at each rebuild (the generation
  // leaves them random); nothing in this chapter keeps particle indices. Off: creation order.
  s.settings.sort_at_rebuild = config.boolean("dem.spatial_sort", true);

  c.end_time_s = config.real("run.end_time", Bounds::positive());
  c.figure = config.string("run.figure", Dim == 2 ? "fig2_9" : "fig2_10");
  c.series_every_s = config.real("run.series_every", Bounds::positive());
  c.snapshots_s = sorted_times(config, "run.snapshots");
  c.checkpoint_every = config.integer("run.checkpoint_every", 2000000, Bounds::closed(1, 1e15));
  c.speedup_moments_s = sorted_times(config, "speedup.moments");
  c.speedup_steps = config.integer("speedup.steps", 200000, Bounds::closed(0, 1e9));
  for (double t : c.speedup_moments_s)
    if (t > c.end_time_s)
      throw InputError("speedup.moments", format("{}", t), format("<= run.end_time = {}", c.end_time_s));
  return c;
}

template <int Dim>
void fill(DieFillingCase<Dim>& c) {
  std::vector<dem::ParticleSpecies> species;
  for (const auto& s : c.species) species.push_back(s.species);
  Rng rng(c.seed);
  const double gap = c.system.settings.tolerance_m;
  const auto placed = dem::generate_random<Dim>(species, c.fill_lo, c.fill_hi, gap, rng, "species");
  for (const auto& p : placed)
    c.system.particles.add(p.position, p.species->radius_m, p.species->density_kg_m3,
                           p.species->material, p.species->type);
  c.system.settings.time_step_s = c.safety * c.system.rayleigh_time_step();
  log::info("generated {} particles in the fill region; Δt = {} s ({} × Rayleigh step, Eq. 2.13)",
            c.system.particles.size(), c.system.settings.time_step_s, c.safety);
}

double case_time_step(const Config& config) {
  std::map<std::string, dem::Material> materials;
  for (const auto& name : config.table_keys("materials")) materials[name] = dem::read_material(config, name);
  double dt = std::numeric_limits<double>::infinity();
  for (const auto& name : config.table_keys("species")) {
    const std::string k = "species." + name + ".";
    const dem::Material& m = materials.at(config.string(k + "material"));
    dt = std::min(dt, units::rayleigh_time_step(0.5 * config.real(k + "diameter"),
                                                config.real(k + "density"), m.young_pa, m.poisson));
  }
  return config.real("dem.safety", 0.1) * dt;
}

template DieFillingCase<2> load_die_filling<2>(const Config&);
template DieFillingCase<3> load_die_filling<3>(const Config&);
template void fill<2>(DieFillingCase<2>&);
template void fill<3>(DieFillingCase<3>&);

}  // namespace pfdem::ch2
