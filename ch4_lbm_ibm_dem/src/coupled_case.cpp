#include "coupled_case.hpp"

#include <cmath>

#include "pfdem/core/errors.hpp"
#include "pfdem/core/log.hpp"
#include "pfdem/dem/contact_model.hpp"
#include "pfdem/dem/material_config.hpp"

namespace pfdem::ch4 {

namespace {

int material_index(const std::vector<dem::Material>& materials, const std::string& key,
                   const std::string& name) {
  for (size_t m = 0; m < materials.size(); ++m)
    if (materials[m].name == name) return int(m);
  throw InputError(key, name, "a material defined under [materials]");
}

// One [[particles]] entry: explicit positions, or the staggered rows of the 504-disc case
// (thesis §4.3.5: rows of `per_row` discs, gap between discs and rows, a gap to the lid, and a
// left gap that alternates between odd and even rows, counted from the top).
void read_particles(const Config& c, size_t entry, const std::vector<dem::Material>& materials,
                    double width_m, double height_m, std::vector<DiscSpec>& discs) {
  const std::string k = "particles[" + std::to_string(entry) + "].";
  DiscSpec d;
  d.diameter_m = c.real(k + "diameter", Bounds::positive());
  d.density_kg_m3 = c.real(k + "density", Bounds::positive());
  d.material = material_index(materials, k + "material", c.string(k + "material"));
  if (c.has(k + "positions")) {
    for (const auto& p : c.real_rows(k + "positions", 2)) {
      d.position_m = Vec2(p[0], p[1]);
      discs.push_back(d);
    }
    return;
  }
  const long long rows = c.integer(k + "rows", Bounds::closed(1, 1e4));
  const long long per_row = c.integer(k + "per_row", Bounds::closed(1, 1e4));
  const double gap = c.real(k + "gap", Bounds::non_negative());
  const double lid_gap = c.real(k + "lid_gap", Bounds::non_negative());
  const double left_odd = c.real(k + "left_gap_odd", Bounds::non_negative());
  const double left_even = c.real(k + "left_gap_even", Bounds::non_negative());
  const double r = 0.5 * d.diameter_m;
  for (long long row = 0; row < rows; ++row) {
    const double y = height_m - lid_gap - r - double(row) * (d.diameter_m + gap);
    const double left = row % 2 == 0 ? left_odd : left_even;  // row 0 is the first (odd) row
    for (long long i = 0; i < per_row; ++i) {
      d.position_m = Vec2(left + r + double(i) * (d.diameter_m + gap), y);
      if (d.position_m.x() + r > width_m || y - r < 0)
        throw InputError(k + "rows", format("row {} disc {} at ({}, {}) m", row + 1, i + 1,
                                            d.position_m.x(), y),
                         format("inside the {} x {} m box", width_m, height_m));
      discs.push_back(d);
    }
  }
}

}  // namespace

const std::vector<std::string>& study_names() {
  static const std::vector<std::string> names = {"cavity_settling", "ten_cate", "gondret",
                                                 "dkt", "sediment"};
  return names;
}

CoupledCase load_case(const Config& c, const std::string& name) {
  CoupledCase k;
  k.name = name;
  k.fluid_density_kg_m3 = c.real("fluid.density", Bounds::positive());
  k.viscosity_pa_s = c.real("fluid.viscosity", Bounds::positive());
  const auto g = c.reals("fluid.gravity", std::vector<double>{0.0, -9.81});
  if (g.size() != 2) throw InputError("fluid.gravity", format("{} components", g.size()), "2 (x, y)");
  k.gravity_m_s2 = Vec2(g[0], g[1]);

  k.dx_m = c.real("lattice.dx", Bounds::positive());
  k.nx = int(c.integer("lattice.nx", Bounds::closed(8, 1e5)));
  k.ny = int(c.integer("lattice.ny", Bounds::closed(8, 1e5)));
  k.tau = c.real("lattice.tau", Bounds::above(0.5));
  k.dt_s = units::lbm_time_step(k.dx_m, k.tau, k.viscosity_pa_s / k.fluid_density_kg_m3);
  const char* faces[4][3] = {{"left", "0", "0"}, {"right", "0", "1"}, {"bottom", "1", "0"},
                             {"top", "1", "1"}};
  for (const auto& f : faces) {
    const std::string key = std::string("boundary.") + f[0];
    k.boundaries.set(f[1][0] - '0', f[2][0] - '0',
                     lbm::parse_boundary_type(key, c.choice(key, "wall", {"wall", "open", "periodic"})));
  }
  k.boundaries.validate();
  const double width = k.nx * k.dx_m, height = k.ny * k.dx_m;

  k.marker_spacing_lu = c.real("ibm.spacing", 0.29, Bounds{0.1, 1.0});
  k.internal_fluid = c.choice("ibm.internal_fluid", "lattice", {"lattice", "none"}) == "lattice"
                         ? InternalFluid::lattice
                         : InternalFluid::none;
  // Near-wall spreading (ibm::WallSpreading): renormalize keeps all of a point's force in the
  // fluid; absorb leaves the part beyond a wall to the wall.
  k.wall_spreading = c.choice("ibm.wall_spreading", "renormalize", {"renormalize", "absorb"}) == "absorb"
                         ? ibm::WallSpreading::absorb
                         : ibm::WallSpreading::renormalize;

  dem::Material wall;
  wall.name = "wall";
  k.materials.push_back(wall);
  for (const std::string& m : c.table_keys("materials")) {
    if (m == "wall") {
      k.materials[0] = dem::read_material(c, m);
    } else {
      k.materials.push_back(dem::read_material(c, m));
    }
  }
  if (!(k.materials[0].young_pa > 0))
    throw InputError("materials.wall", "(missing)", "a [materials.wall] table for the box walls");
  const size_t entries = c.table_count("particles");
  if (entries == 0) throw InputError("particles", "(none)", "at least one [[particles]] entry");
  for (size_t e = 0; e < entries; ++e) read_particles(c, e, k.materials, width, height, k.discs);
  for (size_t i = 0; i < k.discs.size(); ++i) {
    const DiscSpec& d = k.discs[i];
    const double r = 0.5 * d.diameter_m;
    if (d.position_m.x() - r < 0 || d.position_m.x() + r > width || d.position_m.y() - r < 0 ||
        d.position_m.y() + r > height)
      throw InputError(format("particle {} position", i),
                       format("({}, {}) m, radius {} m", d.position_m.x(), d.position_m.y(), r),
                       format("inside the box [0, {}] x [0, {}] m", width, height));
  }
  k.disc_depth_m = c.real("dem.disc_depth", 0.0, Bounds::non_negative());

  k.contact = c.choice("dem.contact", "hertz-mindlin", dem::contact_model_names());
  k.timestep = c.choice("dem.timestep", "subcycle", {"subcycle", "density"}) == "subcycle"
                   ? DemTimeStep::subcycle
                   : DemTimeStep::density;
  k.safety = c.real("dem.safety", 0.2, Bounds{0.0, 1.0, true, false});
  k.density_factor = c.real("dem.density_factor", 100.0, Bounds{1.0, 1e12});
  if (k.timestep == DemTimeStep::subcycle) k.density_factor = 1.0;
  k.max_overlap_fraction = c.real("dem.max_overlap", 0.1, Bounds{0.0, 1.0, true, false});
  k.repulsion = c.choice("dem.repulsion", "none", {"none", "lennard-jones"}) == "none"
                    ? Repulsion::none
                    : Repulsion::lennard_jones;
  k.lj_epsilon_j = c.real("dem.lj_epsilon", 5e-9, Bounds::positive());
  k.lj_threshold_m = c.real("dem.lj_threshold", k.dx_m, Bounds::positive());

  k.end_time_s = c.real("run.end_time", Bounds::positive());
  k.series_every_s = c.real("run.series_every", Bounds::positive());
  k.field_every_s = c.real("run.field_every", Bounds::positive());
  k.snapshots_s = c.reals("run.snapshots", std::vector<double>{}, Bounds::non_negative());
  k.checkpoint_every = c.integer("run.checkpoint_every", 5000, Bounds::closed(1, 1e12));
  k.stop_gap_to_open_face_m = c.real("run.stop_gap_to_open_face", 0.0, Bounds::non_negative());

  k.study = c.choice("validation.study", "cavity_settling", study_names());
  k.reference_velocity_m_s = c.real("validation.reference_velocity", 0.0);
  k.reference_value = c.real("validation.reference", 0.0);
  k.reference_tolerance = c.real("validation.tolerance", 0.1, Bounds::non_negative());
  return k;
}

}  // namespace pfdem::ch4
