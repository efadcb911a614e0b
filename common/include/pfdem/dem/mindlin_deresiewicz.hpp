// Mindlin–Deresiewicz tangential contact with loading history (Eq. 2.6–2.7), in the incremental
// form of Thornton & Yin (1991, Powder Technol. 65:153):
//   ΔT = 8 G* a θ_k Δδ + (−1)^k μ ΔN (1 − θ_k),   a = sqrt(δ_n R*),
//   loading   θ³ = 1 − (T + μΔN)/(μN),
//   unloading θ³ = 1 − (T* − T + 2μΔN)/(2μN),
//   reloading θ³ = 1 − (T − T** + 2μΔN)/(2μN),
// with T*, T** the forces at the last reversals and sliding when |T| ≥ μN. When N decreases,
// T* and T** scale with N (Thornton & Yin). The history is one-dimensional: it is tracked along
// the axis of the first loading (exact in 2D, where the tangent is a line); in 3D the component
// of Δδ normal to that axis loads elastically with the same stiffness 8G*aθ.
//
// Written for speed as well as clarity (it is the hot spot of every Hertz–Mindlin run): the
// branch changes are selects rather than jumps, because in a dense vibrating bed the reversals
// of Δδ and ΔN are unpredictable and each mispredicted jump would throw away the work the CPU
// overlaps from neighbouring contacts; and 1/(μN) is formed once, off the chain of dependent
// operations that leads from the stored force to the new one.
#pragma once

#include <algorithm>
#include <cmath>

#include "pfdem/dem/contact_history.hpp"
#include "pfdem/dem/cube_root.hpp"
#include "pfdem/dem/material.hpp"
#include "pfdem/dem/tangential_frame.hpp"

namespace pfdem::dem {

struct MindlinDeresiewiczTangential {
  enum Branch { loading = 0, unloading = 1, reloading = 2 };

  // Returns the new tangential force T (along the displacement of body 1 relative to body 2).
  template <int Dim>
  PFDEM_HD Vec<Dim> update(const ContactPair& c, double normal_force, double overlap,
                           const Vec<Dim>& normal, const Vec<Dim>& increment,
                           ContactHistory<Dim>& h) const {
    const double mu = c.material.friction;
    const double n_prev = h.normal_force_prev;
    h.normal_force_prev = normal_force;
    if (mu * normal_force <= 0) {
      h.tangential_force = Vec<Dim>::Zero();
      h.branch = loading;
      return h.tangential_force;
    }
    const double mu_n = mu * normal_force;
    const double inv_mu_n = 1 / mu_n;
    const double mu_dn = mu * (normal_force - n_prev);  // μΔN
    // Normal unloading (N < N_prev) shrinks the remembered reversal forces by N/N_prev; written
    // as a minimum, which also gives 1 for a new contact (N_prev = 0: N/0 = ∞).
    const double shrink = std::min(1.0, normal_force / n_prev);
    double reversal = h.reversal_force * shrink;      // T*
    double rereversal = h.rereversal_force * shrink;  // T**

    Vec<Dim> t = rotate_into_tangent_plane<Dim>(h.tangential_force, normal);
    // The loading axis: the stored unit axis projected into the new tangent plane, made unit.
    Vec<Dim> axis = h.axis - dot(h.axis, normal) * normal;
    const double axis2 = squared_norm(axis);
    int64_t branch = h.branch;
    double s = h.axis_sign;
    if (axis2 == 0) {  // a new contact (or one whose axis turned normal): the axis is Δδ's
      const double inc = norm(increment);
      if (inc == 0) {
        h.tangential_force = t;
        h.reversal_force = reversal;
        h.rereversal_force = rereversal;
        return t;
      }
      axis = increment / inc;
      s = 1;
      branch = loading;
    } else {
      axis *= 1 / std::sqrt(axis2);
    }
    // Scalar history along the axis, signed so that virgin loading increases u.
    const double along = dot(t, axis);
    double u = s * along;
    const double du = s * dot(increment, axis);
    const Vec<Dim> perpendicular = increment - dot(increment, axis) * axis;

    // Reversals: loading or reloading with du < 0 starts unloading from T* = u; unloading with
    // du > 0 starts reloading from T** = u.
    const bool reverse = branch != unloading && du < 0;
    const bool rereverse = branch == unloading && du > 0;
    reversal = reverse ? u : reversal;
    rereversal = rereverse ? u : rereversal;
    branch = reverse ? int64_t(unloading) : rereverse ? int64_t(reloading) : branch;

    const double excess = branch == loading     ? u + mu_dn
                          : branch == unloading ? reversal - u + 2 * mu_dn
                                                : u - rereversal + 2 * mu_dn;
    const double theta3 = 1 - excess * (branch == loading ? inv_mu_n : 0.5 * inv_mu_n);
    const double theta = cube_root(std::clamp(theta3, 0.0, 1.0));
    const double stiffness = 8.0 * c.material.shear_eff * std::sqrt(overlap * c.radius_eff) * theta;
    const double sign_k = branch == unloading ? -1.0 : 1.0;
    u += stiffness * du + sign_k * mu_dn * (1 - theta);

    // Branch ends: reloading past T* rejoins the virgin curve; unloading past −T* is virgin
    // loading in the opposite direction.
    const bool rejoin = branch == reloading && u >= reversal;
    const bool flip = branch == unloading && u <= -reversal;
    s = flip ? -s : s;
    u = flip ? -u : u;
    branch = rejoin || flip ? int64_t(loading) : branch;

    t = (s * u) * axis + (t - along * axis) + stiffness * perpendicular;
    const double magnitude2 = squared_norm(t);
    if (magnitude2 >= mu_n * mu_n) {  // sliding: Coulomb limit, history restarts on the virgin curve
      t *= mu_n / std::sqrt(magnitude2);
      s = dot(t, axis) >= 0 ? 1 : -1;
      branch = loading;
    }
    h.axis = axis;
    h.axis_sign = s;
    h.branch = branch;
    h.reversal_force = reversal;
    h.rereversal_force = rereversal;
    h.tangential_force = t;
    return t;
  }
};

}  // namespace pfdem::dem
