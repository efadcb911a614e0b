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
#include "pfdem/core/vec.hpp"
#include "pfdem/dem/contact_history.hpp"
#include "pfdem/dem/material.hpp"
#include "pfdem/dem/walls.hpp"

namespace pfdem::dem {

// What a contact sees of one body.
template <int Dim>
struct BodyState {
  Vec<Dim> x, v;
  Angular<Dim> w;
  double radius, mass;
};

// Force on body 1 and the lever term n × F_t (the torque on either body is its radius times it).
template <int Dim>
struct ContactResult {
  Vec<Dim> force_on_1;
  Angular<Dim> arm;
  double overlap;  // > 0: in contact
};

// Pair of particles. Returns false (and resets the history) when they do not touch.
template <int Dim, class Model>
PFDEM_HD bool particle_contact(const Model& law, const PairMaterial& material,
                                      const BodyState<Dim>& b1, const BodyState<Dim>& b2,
                                      double dt, ContactHistory<Dim>& h, ContactResult<Dim>& out) {
  const Vec<Dim> d = b2.x - b1.x;
  const double dist2 = squared_norm(d);
  const double reach = b1.radius + b2.radius;
  if (dist2 >= reach * reach) {
    if (h.active()) h = ContactHistory<Dim>{};
    return false;
  }
  const double dist = std::sqrt(dist2);
  const Vec<Dim> normal = d * (1 / dist);  // one division, not Dim
  out.overlap = reach - dist;
  const ContactPair c{material, effective(b1.radius, b2.radius), effective(b1.mass, b2.mass)};
  const Vec<Dim> v_rel = b1.v - b2.v + cross(b1.w, Vec<Dim>(b1.radius * normal)) +
                         cross(b2.w, Vec<Dim>(b2.radius * normal));
  Vec<Dim> tangential;
  out.force_on_1 = law.contact_force(c, normal, out.overlap, v_rel, dt, h, tangential);
  out.arm = cross(normal, tangential);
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
