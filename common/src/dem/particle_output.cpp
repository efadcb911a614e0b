#include "pfdem/dem/particle_output.hpp"

namespace pfdem::dem {

namespace {
template <int Dim>
void push3(std::vector<double>& out, const Vec<Dim>& v) {
  out.push_back(v[0]);
  out.push_back(v[1]);
  out.push_back(Dim == 3 ? v[Dim - 1] : 0.0);
}
void push_angular(std::vector<double>& out, double w) {
  out.insert(out.end(), {0.0, 0.0, w});
}
void push_angular(std::vector<double>& out, const Vec3& w) { out.insert(out.end(), {w.x(), w.y(), w.z()}); }
}  // namespace

template <int Dim>
io::PolyData particles_to_polydata(const DemSystem<Dim>& system) {
  const auto& P = system.particles;
  io::PolyData data;
  for (size_t i = 0; i < P.size(); ++i) push3<Dim>(data.points, P.position[i]);
  std::vector<double> radius, velocity, omega, force, density;
  std::vector<int64_t> id, type;
  for (size_t i = 0; i < P.size(); ++i) {
    radius.push_back(P.radius[i]);
    push3<Dim>(velocity, P.velocity[i]);
    push_angular(omega, P.angular_velocity[i]);
    push3<Dim>(force, P.force[i]);
    density.push_back(P.density[i]);
    id.push_back(int64_t(P.id[i]));
    type.push_back(P.type[i]);
  }
  data.add("radius", 1).values = std::move(radius);
  data.add("velocity", 3).values = std::move(velocity);
  data.add("angular_velocity", 3).values = std::move(omega);
  data.add("force", 3).values = std::move(force);
  data.add("density", 1).values = std::move(density);
  data.add_int("id").int_values = std::move(id);
  data.add_int("type").int_values = std::move(type);
  return data;
}

template <int Dim>
io::UnstructuredGrid walls_to_grid(const DemSystem<Dim>& system) {
  io::UnstructuredGrid grid;
  std::vector<int64_t> material;
  for (const auto& w : system.walls) {
    if (!w.present(system.time_s) || w.shape == Wall<Dim>::Shape::plane) continue;
    const Vec<Dim> o = w.origin + w.displacement(system.time_s);
    const int64_t first = int64_t(grid.points.size() / 3);
    if (w.shape == Wall<Dim>::Shape::segment) {
      push3<Dim>(grid.points, o);
      push3<Dim>(grid.points, Vec<Dim>(o + w.edge1));
      grid.connectivity.insert(grid.connectivity.end(), {first, first + 1});
      grid.types.push_back(3);  // VTK_LINE
    } else {
      for (const Vec<Dim>& p : {o, Vec<Dim>(o + w.edge1), Vec<Dim>(o + w.edge1 + w.edge2),
                                Vec<Dim>(o + w.edge2)})
        push3<Dim>(grid.points, p);
      grid.connectivity.insert(grid.connectivity.end(), {first, first + 1, first + 2, first + 3});
      grid.types.push_back(9);  // VTK_QUAD
    }
    grid.offsets.push_back(int64_t(grid.connectivity.size()));
    material.push_back(w.material);
  }
  io::DataArray m;
  m.name = "material";
  m.int_values = std::move(material);
  grid.cell_data.push_back(std::move(m));
  return grid;
}

template io::PolyData particles_to_polydata<2>(const DemSystem<2>&);
template io::PolyData particles_to_polydata<3>(const DemSystem<3>&);
template io::UnstructuredGrid walls_to_grid<2>(const DemSystem<2>&);
template io::UnstructuredGrid walls_to_grid<3>(const DemSystem<3>&);

}  // namespace pfdem::dem
