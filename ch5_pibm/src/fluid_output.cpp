#include "fluid_output.hpp"

#include "pfdem/dem/particle_output.hpp"
#include "pfdem/io/table.hpp"
#include "pfdem/lbm/d2q9.hpp"
#include "pfdem/lbm/d3q15.hpp"
#include "pfdem/lbm/grid.hpp"

namespace pfdem::ch5 {

template <class L>
io::ImageData fluid_to_image(const PibmSolver<L>& solver) {
  constexpr int dim = L::dim;
  const auto& fluid = solver.fluid();
  const auto& grid = fluid.grid();
  const auto& s = solver.scale();
  io::ImageData image;
  for (int a = 0; a < dim; ++a) {
    image.dims[a] = grid.n[size_t(a)];
    image.origin[a] = 0.5 * s.dx_m;
  }
  image.spacing[0] = image.spacing[1] = image.spacing[2] = s.dx_m;
  const size_t cells = grid.cells();
  std::vector<double> velocity(3 * cells, 0.0), pressure(cells);
  const double to_m_s = s.dx_m / s.dt_s;
  const double to_pa = s.density_kg_m3 * to_m_s * to_m_s / 3.0;  // c_s² = 1/3 lattice units
  for (size_t c = 0; c < cells; ++c) {
    const Vec<dim> v = fluid.velocity(c) * to_m_s;
    for (int d = 0; d < dim; ++d) velocity[3 * c + size_t(d)] = v[d];
    pressure[c] = (fluid.density(c) - 1.0) * to_pa;
  }
  image.point_data.push_back({"velocity", 3, std::move(velocity), {}});
  image.point_data.push_back({"pressure", 1, std::move(pressure), {}});
  return image;
}

template <class L>
io::PolyData particles_to_vtp(const PibmSolver<L>& solver) {
  constexpr int dim = L::dim;
  io::PolyData data = dem::particles_to_polydata(solver.dem());
  const auto& bodies = solver.setup().bodies;
  for (auto& a : data.point_data)
    if (a.name == "density")
      for (size_t i = 0; i < bodies.size(); ++i) a.values[i] = bodies[i].density_kg_m3;
  auto& f = data.add("fluid_force", 3);
  for (const auto& v : solver.fluid_force_n()) f.values.insert(f.values.end(), {v[0], v[1], dim == 3 ? v[2] : 0.0});
  return data;
}

template <class L>
void write_slice(const PibmSolver<L>& solver, const std::filesystem::path& file) {
  constexpr int dim = L::dim;
  const auto& fluid = solver.fluid();
  const auto& grid = fluid.grid();
  const auto& s = solver.scale();
  const double to_m_s = s.dx_m / s.dt_s;
  if constexpr (dim == 3) {
    io::CsvWriter csv(file, {"x_m", "z_m", "u_m_s", "w_m_s"});
    const int y = grid.n[1] / 2;
    for (int z = 0; z < grid.n[2]; ++z)
      for (int x = 0; x < grid.n[0]; ++x) {
        const Vec3 v = fluid.velocity(grid.index({x, y, z})) * to_m_s;
        csv.row({lbm::Grid<3>::to_si(x, s.dx_m), lbm::Grid<3>::to_si(z, s.dx_m), v.x(), v.z()});
      }
  } else {
    io::CsvWriter csv(file, {"x_m", "y_m", "u_m_s", "v_m_s"});
    for (int y = 0; y < grid.n[1]; ++y)
      for (int x = 0; x < grid.n[0]; ++x) {
        const Vec2 v = fluid.velocity(grid.index({x, y})) * to_m_s;
        csv.row({lbm::Grid<2>::to_si(x, s.dx_m), lbm::Grid<2>::to_si(y, s.dx_m), v.x(), v.y()});
      }
  }
}

template io::ImageData fluid_to_image(const PibmSolver<lbm::D2Q9>&);
template io::ImageData fluid_to_image(const PibmSolver<lbm::D3Q15>&);
template io::PolyData particles_to_vtp(const PibmSolver<lbm::D2Q9>&);
template io::PolyData particles_to_vtp(const PibmSolver<lbm::D3Q15>&);
template void write_slice(const PibmSolver<lbm::D2Q9>&, const std::filesystem::path&);
template void write_slice(const PibmSolver<lbm::D3Q15>&, const std::filesystem::path&);

}  // namespace pfdem::ch5
