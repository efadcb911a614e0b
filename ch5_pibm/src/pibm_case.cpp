#include "pibm_case.hpp"

#include <algorithm>
#include <cmath>

#include "pfdem/core/errors.hpp"
#include "pfdem/core/log.hpp"
#include "pfdem/core/rng.hpp"
#include "pfdem/core/units.hpp"
#include "pfdem/dem/contact_model.hpp"
#include "pfdem/dem/generation.hpp"
#include "pfdem/dem/material_config.hpp"

namespace pfdem::ch5 {

namespace {

int material_index(const std::vector<dem::Material>& materials, const std::string& key,
                   const std::string& name) {
  for (size_t m = 0; m < materials.size(); ++m)
    if (materials[m].name == name) return int(m);
  throw InputError(key, name, "a material defined under [materials]");
}

Vec3 point(const std::vector<double>& p, int dim) {
  return dim == 3 ? Vec3(p[0], p[1], p[2]) : Vec3(p[0], p[1], 0.0);
}

// One [[particles]] entry: explicit `positions`, a regular `array` or `random` placement.
void read_particles(const Config& c, size_t entry, const PibmCase& k, std::vector<BodySpec>& out) {
  const std::string p = "particles[" + std::to_string(entry) + "].";
  BodySpec b;
  b.diameter_m = c.real(p + "diameter", Bounds::positive());
  b.density_kg_m3 = c.real(p + "density", Bounds::positive());
  b.material = material_index(k.materials, p + "material", c.string(p + "material"));
  b.kind = c.boolean(p + "fixed", false) ? BodyKind::pibm_fixed : BodyKind::pibm;
  std::vector<Vec3> positions;
  if (c.has(p + "positions")) {
    for (const auto& row : c.real_rows(p + "positions", size_t(k.dim))) positions.push_back(point(row, k.dim));
  } else if (c.has(p + "array")) {
    const auto counts = c.reals(p + "array", size_t(k.dim), Bounds::closed(1, 1e4));
    std::array<long long, 3> n{1, 1, 1};
    for (int d = 0; d < k.dim; ++d) n[d] = (long long)counts[d];
    const double layer_gap = c.real(p + "layer_gap", Bounds::non_negative());
    const double top_gap = c.real(p + "top_gap", Bounds::non_negative());
    positions = array_positions(k.dim, k.box_m(), n, b.diameter_m, layer_gap, top_gap, p + "array");
  } else if (c.has(p + "random")) {
    const long long count = c.integer(p + "random", Bounds::closed(1, 1e7));
    const auto lo = c.reals(p + "region_lo", size_t(k.dim), Bounds::non_negative());
    const auto hi = c.reals(p + "region_hi", size_t(k.dim), Bounds::non_negative());
    const double gap = c.real(p + "gap", 0.0, Bounds::non_negative());
    Rng rng(uint64_t(c.integer(p + "seed", 1, Bounds::closed(0, 9.0e18))));
    const std::vector<dem::ParticleSpecies> species{{0.5 * b.diameter_m, size_t(count), b.density_kg_m3, 0, 0}};
    if (k.dim == 2) {
      for (const auto& g : dem::generate_random<2>(species, Vec2(lo[0], lo[1]), Vec2(hi[0], hi[1]), gap, rng, p + "random"))
        positions.push_back(Vec3(g.position.x(), g.position.y(), 0.0));
    } else {
      for (const auto& g : dem::generate_random<3>(species, Vec3(lo[0], lo[1], lo[2]), Vec3(hi[0], hi[1], hi[2]), gap, rng, p + "random"))
        positions.push_back(g.position);
    }
  } else {
    throw InputError(p + "positions", "(missing)", "one of positions, array or random");
  }
  for (const Vec3& x : positions) {
    b.position_m = x;
    out.push_back(b);
  }
}

void read_obstacles(const Config& c, size_t entry, const PibmCase& k, std::vector<BodySpec>& out) {
  const std::string p = "obstacles[" + std::to_string(entry) + "].";
  BodySpec b;
  b.kind = BodyKind::ibm_fixed;
  b.diameter_m = c.real(p + "diameter", Bounds::positive());
  b.density_kg_m3 = c.real(p + "density", Bounds::positive());
  b.material = material_index(k.materials, p + "material", c.string(p + "material"));
  if (b.diameter_m < 2 * k.dx_m)
    throw InputError(p + "diameter", format("{} m", b.diameter_m),
                     format(">= 2 dx = {} m: a full-IBM sphere must span the lattice (smaller ones are PIBM particles)", 2 * k.dx_m));
  for (const auto& row : c.real_rows(p + "positions", size_t(k.dim))) {
    b.position_m = point(row, k.dim);
    out.push_back(b);
  }
}

}  // namespace

size_t PibmCase::moving_count() const {
  return size_t(std::count_if(bodies.begin(), bodies.end(), [](const BodySpec& b) { return b.kind == BodyKind::pibm; }));
}

const std::vector<std::string>& study_names() {
  static const std::vector<std::string> names = {"single_particle", "sediment", "porosity",
                                                 "hybrid", "cost_scaling"};
  return names;
}

std::vector<Vec3> array_positions(int dim, const Vec3& box, const std::array<long long, 3>& counts,
                                  double d, double layer_gap, double top_gap, const std::string& key) {
  const int up = dim - 1;  // the vertical axis
  std::vector<Vec3> out;
  std::array<double, 3> gap{};
  for (int a = 0; a < up; ++a) {
    gap[a] = (box[a] - double(counts[a]) * d) / double(counts[a] + 1);
    if (gap[a] < 0)
      throw InputError(key, format("{} particles of {} m across {} m", counts[a], d, box[a]),
                       "a row that fits the box");
  }
  const double r = 0.5 * d;
  const long long layers = counts[size_t(up)];
  const long long per_layer = dim == 3 ? counts[0] * counts[1] : counts[0];
  for (long long l = 0; l < layers; ++l) {
    const double z = box[up] - top_gap - r - double(l) * (d + layer_gap);
    if (z - r < 0) throw InputError(key, format("layer {} at {} m", l + 1, z), "layers inside the box");
    for (long long i = 0; i < per_layer; ++i) {
      Vec3 x = Vec3::Zero();
      const long long ix = i % counts[0], iy = i / counts[0];
      x[0] = gap[0] + r + double(ix) * (d + gap[0]);
      if (dim == 3) x[1] = gap[1] + r + double(iy) * (d + gap[1]);
      x[up] = z;
      out.push_back(x);
    }
  }
  return out;
}

PibmCase load_case(const Config& c, const std::string& name) {
  PibmCase k;
  k.name = name;
  k.dim = int(c.integer("lattice.dim", 3, Bounds::closed(2, 3)));
  k.fluid_density_kg_m3 = c.real("fluid.density", Bounds::positive());
  k.viscosity_pa_s = c.real("fluid.viscosity", Bounds::positive());
  const auto g = c.reals("fluid.gravity", k.dim == 3 ? std::vector<double>{0, 0, -9.8} : std::vector<double>{0, -9.8});
  if (g.size() != size_t(k.dim))
    throw InputError("fluid.gravity", format("{} components", g.size()), format("{} (one per axis)", k.dim));
  k.gravity_m_s2 = point(g, k.dim);

  k.dx_m = c.real("lattice.dx", Bounds::positive());
  const char* axes[3] = {"lattice.nx", "lattice.ny", "lattice.nz"};
  for (int a = 0; a < k.dim; ++a) k.n[size_t(a)] = int(c.integer(axes[a], Bounds::closed(3, 1e5)));
  k.tau = c.real("lattice.tau", Bounds::above(0.5));
  k.dt_s = units::lbm_time_step(k.dx_m, k.tau, k.viscosity_pa_s / k.fluid_density_kg_m3);
  for (int a = 0; a < k.dim; ++a)
    for (int side = 0; side < 2; ++side) {
      const std::string key = lbm::face_name(k.dim, a, side);
      k.faces[size_t(2 * a + side)] = lbm::parse_boundary_type(key, c.choice(key, "wall", {"wall", "periodic"}));
    }

  dem::Material wall;
  wall.name = "wall";
  k.materials.push_back(wall);
  for (const std::string& m : c.table_keys("materials")) {
    if (m == "wall")
      k.materials[0] = dem::read_material(c, m);
    else
      k.materials.push_back(dem::read_material(c, m));
  }
  if (!(k.materials[0].young_pa > 0))
    throw InputError("materials.wall", "(missing)", "a [materials.wall] table for the box walls");
  const size_t entries = c.table_count("particles");
  if (entries == 0) throw InputError("particles", "(none)", "at least one [[particles]] entry");
  for (size_t e = 0; e < entries; ++e) read_particles(c, e, k, k.bodies);
  for (size_t e = 0; e < c.table_count("obstacles"); ++e) read_obstacles(c, e, k, k.bodies);
  k.ibm_spacing_lu = c.real("ibm.spacing", 0.5, Bounds{0.1, 1.0});
  k.wall_spreading = c.choice("pibm.wall_spreading", "absorb", {"absorb", "renormalize"}) == "absorb"
                         ? WallSpreading::absorb
                         : WallSpreading::renormalize;
  const Vec3 box = k.box_m();
  for (size_t i = 0; i < k.bodies.size(); ++i) {
    const BodySpec& b = k.bodies[i];
    const double r = 0.5 * b.diameter_m;
    for (int a = 0; a < k.dim; ++a)
      if (b.position_m[a] - r < 0 || b.position_m[a] + r > box[a])
        throw InputError(format("particle {} position", i),
                         format("({}, {}, {}) m, radius {} m", b.position_m[0], b.position_m[1], b.position_m[2], r),
                         format("inside the box [0, {}] x [0, {}] x [0, {}] m", box[0], box[1], box[2]));
  }
  if (k.moving_count() == 0 && c.string("validation.study", "") != "cost_scaling")
    throw InputError("particles", "(no moving particle)", "at least one PIBM particle that is not fixed");

  k.contact = c.choice("dem.contact", "hertz-mindlin", dem::contact_model_names());
  k.timestep = c.choice("dem.timestep", "density", {"subcycle", "density"}) == "subcycle" ? DemTimeStep::subcycle
                                                                                            : DemTimeStep::density;
  k.safety = c.real("dem.safety", 0.2, Bounds{0.0, 1.0, true, false});
  k.density_factor = c.real("dem.density_factor", 1.0e9, Bounds{1.0, 1e14});
  if (k.timestep == DemTimeStep::subcycle) k.density_factor = 1.0;
  k.max_overlap_fraction = c.real("dem.max_overlap", 0.1, Bounds{0.0, 1.0, true, false});

  k.end_time_s = c.real("run.end_time", Bounds::positive());
  k.series_every_s = c.real("run.series_every", Bounds::positive());
  k.field_every_s = c.real("run.field_every", Bounds::positive());
  k.snapshots_s = c.reals("run.snapshots", std::vector<double>{}, Bounds::non_negative());
  k.checkpoint_every = c.integer("run.checkpoint_every", 20000, Bounds::closed(1, 1e12));
  k.sample = size_t(c.integer("run.sample", 0, Bounds::closed(0, 1e9)));
  k.bottom_map_cells = int(c.integer("run.bottom_map_cells", 30, Bounds::closed(1, 1000)));

  k.study = c.choice("validation.study", "sediment", study_names());
  k.thesis_velocity_m_s = c.real("validation.thesis_velocity", 0.0);
  k.tolerance = c.real("validation.tolerance", 0.03, Bounds::non_negative());
  k.strict_size = c.boolean("validation.check_stokes", false);
  k.window_start_s = c.real("validation.window_start", 1.0, Bounds::non_negative());
  const auto band = c.reals("validation.band", std::vector<double>{0.2, 0.8}, Bounds::closed(0, 1));
  if (band.size() != 2 || !(band[0] < band[1]))
    throw InputError("validation.band", format("{} values", band.size()), "[low, high] fractions of the height, low < high");
  k.band = {band[0], band[1]};

  if (k.study == "cost_scaling") {
    for (double v : c.reals("cost.counts", std::nullopt, Bounds::closed(1, 1e7))) k.cost_counts.push_back((long long)v);
    k.cost_steps = int(c.integer("cost.steps", 20, Bounds::closed(1, 1e6)));
    k.ibm_sphere_diameter_lu = c.real("cost.ibm_diameter", 16.0, Bounds::closed(1.0, 1e3));
    for (double v : c.reals("cost.ibm_counts", std::vector<double>{}, Bounds::closed(1, 1e7)))
      k.ibm_counts.push_back((long long)v);
    k.ibm_lattice_2d = int(c.integer("cost.ibm_lattice_2d", 256, Bounds::closed(8, 1e4)));
    k.ibm_lattice_3d = int(c.integer("cost.ibm_lattice_3d", 64, Bounds::closed(8, 1e3)));
    if (k.ibm_sphere_diameter_lu + 6 > std::min(k.ibm_lattice_2d, k.ibm_lattice_3d))
      throw InputError("cost.ibm_diameter", format("{}", k.ibm_sphere_diameter_lu),
                       "at most the comparison lattice side minus 6 nodes");
  }
  return k;
}

}  // namespace pfdem::ch5
