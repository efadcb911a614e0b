// Particles as structure-of-arrays (DESIGN §4): 2D discs of thickness `depth` moving in a plane
// (mass and inertia use that depth; contact laws use the sphere laws with the disc radius, §5.1)
// or 3D spheres. Velocities are the half-step velocities of the central-difference scheme.
#pragma once

#include <cstdint>
#include <numbers>
#include <type_traits>
#include <utility>
#include <vector>

#include "pfdem/core/vec.hpp"

namespace pfdem::dem {

template <int Dim>
struct Particles {
  std::vector<Vec<Dim>> position;
  std::vector<Vec<Dim>> velocity;
  std::vector<Angular<Dim>> angular_velocity;
  std::vector<Vec<Dim>> force;           // last contact + body force (output, diagnostics)
  std::vector<Vec<Dim>> external_force;  // set by couplings (fluid force); added each step
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inertia;
  std::vector<double> density;
  std::vector<int32_t> material;  // index into the system's materials
  std::vector<int32_t> type;      // user label (light/heavy, large/small)
  // Index at creation: stays with the particle when the system stores the particles in spatial
  // order (DemSettings::sort_at_rebuild), so outputs can follow one particle.
  std::vector<uint32_t> id;
  double depth = 0;               // 2D: disc thickness (0 → the diameter, per particle)

  size_t size() const { return position.size(); }

  void add(const Vec<Dim>& x, double r, double rho, int32_t mat, int32_t label,
           const Vec<Dim>& v = Vec<Dim>::Zero()) {
    id.push_back(uint32_t(size()));
    position.push_back(x);
    velocity.push_back(v);
    angular_velocity.push_back(zero_angular<Dim>());
    force.push_back(Vec<Dim>::Zero());
    external_force.push_back(Vec<Dim>::Zero());
    radius.push_back(r);
    double m, inertia_value;
    if constexpr (Dim == 2) {
      const double thickness = depth > 0 ? depth : 2 * r;
      m = rho * std::numbers::pi * r * r * thickness;
      inertia_value = 0.5 * m * r * r;  // disc about its axis
    } else {
      m = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
      inertia_value = 0.4 * m * r * r;  // solid sphere
    }
    mass.push_back(m);
    inertia.push_back(inertia_value);
    density.push_back(rho);
    material.push_back(mat);
    type.push_back(label);
  }

  // Stores the particles in the order `order` (new index i holds old particle order[i]).
  void permute(const std::vector<uint32_t>& order) {
    const auto reorder = [&](auto& values) {
      std::remove_reference_t<decltype(values)> moved(values.size());
      for (size_t i = 0; i < order.size(); ++i) moved[i] = values[order[i]];
      values = std::move(moved);
    };
    reorder(position);
    reorder(velocity);
    reorder(angular_velocity);
    reorder(force);
    reorder(external_force);
    reorder(radius);
    reorder(mass);
    reorder(inertia);
    reorder(density);
    reorder(material);
    reorder(type);
    reorder(id);
  }
};

}  // namespace pfdem::dem
