// The kinematics of one contact, between two particles or a particle and a wall, turned into a
// force by the contact model (contact_model.hpp). Written once, host/device, and called by the
// CPU simulator (system.cpp) and the CUDA simulator (ch2_gpu_dem/src/gpu), so both evaluate the
// same expressions in the same order.
//   normal n from body 1 to body 2, overlap δ = R1 + R2 − |x2 − x1| (Eq. 2.3),
//   velocity of body 1's contact point relative to body 2's: v1 − v2 + ω1 × R1 n + ω2 × R2 n,
//   R* and m* of Eq. 2.4 (a wall: R* = R, m* = m).
#pragma once

#include <cmath>

#include "pfdem/core/host_device.hpp"
#include "pfdem/core/select.hpp"
#include "pfdem/core/vec.hpp"
#include "pfdem/dem/contact_history.hpp"
#include "pfdem/dem/material.hpp"
#include "pfdem/dem/walls.hpp"

namespace pfdem::dem {

// What a contact sees of one body (T = Lanes: one body per contact of a batch).
template <int Dim, class T = double>
struct BodyState {
  Vec<Dim, T> x, v;
  Angular<Dim, T> w;
  T radius, mass;
};

// Force on body 1 and the lever term n × F_t (the torque on either body is its radius times it).
template <int Dim, class T = double>
struct ContactResult {
  Vec<Dim, T> force_on_1;
  Angular<Dim, T> arm;
  T overlap;  // > 0: in contact
};

// Pair of particles known to touch: dist2 = |x2 − x1|² < (R1 + R2)², from the caller's test.
// T = double, or Lanes for a batch of pairs (the CPU simulator, pfdem/core/lanes.hpp).
template <int Dim, class T, class Model>
PFDEM_HD void touching_particle_contact(const Model& law, const PairMaterialOf<T>& material,
                                        const BodyState<Dim, T>& b1, const BodyState<Dim, T>& b2,
                                        const T& dist2, const T& dt, ContactHistory<Dim, T>& h,
                                        ContactResult<Dim, T>& out) {
  using std::sqrt;
  const Vec<Dim, T> d = b2.x - b1.x;
  const T dist = sqrt(dist2);
  const Vec<Dim, T> normal = d * (1 / dist);  // one division, not Dim
  out.overlap = b1.radius + b2.radius - dist;
  const ContactPairOf<T> c{material, effective(b1.radius, b2.radius), effective(b1.mass, b2.mass)};
  const Vec<Dim, T> v_rel = b1.v - b2.v + cross(b1.w, Vec<Dim, T>(b1.radius * normal)) +
                            cross(b2.w, Vec<Dim, T>(b2.radius * normal));
  Vec<Dim, T> tangential;
  out.force_on_1 = law.contact_force(c, normal, out.overlap, v_rel, dt, h, tangential);
  out.arm = cross(normal, tangential);
}

// The touch test of two particles at squared distance dist2 = |x2 − x1|²: they are apart when
// dist2 ≥ (R1 + R2)² (the CPU's contact loop, particle_contact, and the GPU's test of whether to
// load velocities all ask this one).
PFDEM_HD bool particles_apart(double dist2, double r1, double r2) {
  const double reach = r1 + r2;
  return dist2 >= reach * reach;
}

// Pair of particles. Returns false (and resets the history) when they do not touch.
template <int Dim, class Model>
PFDEM_HD bool particle_contact(const Model& law, const PairMaterial& material,
                               const BodyState<Dim>& b1, const BodyState<Dim>& b2, double dt,
                               ContactHistory<Dim>& h, ContactResult<Dim>& out) {
  const double dist2 = squared_norm(Vec<Dim>(b2.x - b1.x));
  if (particles_apart(dist2, b1.radius, b2.radius)) {
    if (h.active()) h = ContactHistory<Dim>{};
    return false;
  }
  touching_particle_contact(law, material, b1, b2, dist2, dt, h, out);
  return true;
}

// Particle (body 1) against a wall at time t. A removed wall never touches; returns false (and
// resets the history) when there is no contact.
template <int Dim, class Model>
PFDEM_HD bool wall_contact(const Model& law, const PairMaterial& material,
                           const WallGeometry<Dim>& wall, double t, const BodyState<Dim>& b1,
                           double dt, ContactHistory<Dim>& h, ContactResult<Dim>& out) {
  Vec<Dim> normal;
  const double gap = wall.present(t) ? wall.gap(b1.x, b1.radius, t, normal) : 1.0;
  if (gap >= 0) {
    if (h.active()) h = ContactHistory<Dim>{};
    return false;
  }
  out.overlap = -gap;
  const ContactPair c{material, b1.radius, b1.mass};
  const Vec<Dim> v_rel = b1.v + cross(b1.w, Vec<Dim>(b1.radius * normal)) - wall.velocity_at(t);
  Vec<Dim> tangential;
  out.force_on_1 = law.contact_force(c, normal, out.overlap, v_rel, dt, h, tangential);
  out.arm = cross(normal, tangential);
  return true;
}

}  // namespace pfdem::dem
