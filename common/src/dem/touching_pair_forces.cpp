// The CPU's contact loop over the touching pairs (DemSystem::touching_pair_forces): the hot
// spot of every DEM run, kept in a file of its own so that its machine code does not change
// with edits to the rest of the step (in system.cpp, GCC's register choices for it followed
// edits to step_with, and its time on die2d_6000 by up to 19 %; docs/benchmarks.md).
// GCC 12's AVX-512 intrinsics, which std::experimental::simd uses on AVX-512 hosts, raise a
// false -Wmaybe-uninitialized (gone in GCC 13); silenced before every include, because it is
// issued inside the intrinsics header.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include "pfdem/dem/system.hpp"

#include <algorithm>
#include <array>
#include <type_traits>
#include <utility>

#include "pfdem/core/lanes.hpp"

namespace pfdem::dem {

namespace {
// Contact laws written for SIMD lanes as well as for double (Hertz, Mindlin–Deresiewicz).
template <class Model, int Dim>
concept LaneLaw = requires(const Model& law, const ContactPairOf<Lanes>& c, const Lanes& x,
                           const Vec<Dim, Lanes>& v, ContactHistory<Dim, Lanes>& h) {
  law.normal.force(c, x, x, h);
  law.tangential.update(c, x, x, v, v, h);
};

template <int Dim, class F>
PFDEM_HD Angular<Dim, Lanes> angular_lanes_of(const F& f) {  // f(l) returns an Angular<Dim>
  if constexpr (Dim == 2) {
    return lanes_of(f);
  } else {
    return vec_lanes_of<3>(f);
  }
}

constexpr size_t kPrefetchAhead = 8;  // contacts
}  // namespace

template <int Dim>
template <class Model>
void DemSystem<Dim>::touching_pair_forces(const Model& law, uint32_t first, size_t count,
                                          double& worst, size_t& worst_particle) {
  const TouchingPair* touch = touching_.data() + first;
  const auto& P = particles;
  const size_t nm = materials.size();
  const double dt = settings.time_step_s;
  const auto note_overlap = [&](double overlap, uint32_t i, uint32_t j) {
    const double r_min = std::min(P.radius[i], P.radius[j]);
    if (overlap > worst * r_min) {  // the ratio is divided out only when larger
      worst = overlap / r_min;
      worst_particle = i;
    }
  };
  // The histories are read in pair order but far apart (one listed pair in five to fifteen
  // touches, 104 bytes each, megabytes in all): fetched a few contacts ahead, their memory
  // latency overlaps the work on the contacts before.
  const auto prefetch_history = [&](uint32_t pair) {
    const auto* bytes = reinterpret_cast<const char*>(&pairs_.history[pair]);
    __builtin_prefetch(bytes, 1);
    __builtin_prefetch(bytes + sizeof(ContactHistory<Dim>) - 1, 1);
  };
  if constexpr (LaneLaw<Model, Dim>) {
    // kLanes contacts at a time, lane l holding touch[b + l]; the last batch repeats its last
    // contact in the lanes left over (their forces are not stored). Lanes are independent, so a
    // contact's result does not depend on its batch (nor on the thread count).
    for (size_t b = 0; b < count; b += size_t(kLanes)) {
      for (size_t l = b + kPrefetchAhead; l < std::min(count, b + kPrefetchAhead + size_t(kLanes)); ++l)
        prefetch_history(touch[l].pair);
      const size_t used = std::min(size_t(kLanes), count - b);
      std::array<uint32_t, kLanes> pair, owner, partner;
      for (int l = 0; l < kLanes; ++l) {
        const TouchingPair& c = touch[b + std::min(size_t(l), used - 1)];
        pair[size_t(l)] = c.pair;
        owner[size_t(l)] = c.owner;
        partner[size_t(l)] = c.partner;
      }
      const auto body = [&](const std::array<uint32_t, kLanes>& id) __attribute__((always_inline)) {
        return BodyState<Dim, Lanes>{
            vec_lanes_of<Dim>([&](int l) -> const auto& { return P.position[id[l]]; }),
            vec_lanes_of<Dim>([&](int l) -> const auto& { return P.velocity[id[l]]; }),
            angular_lanes_of<Dim>([&](int l) -> const auto& { return P.angular_velocity[id[l]]; }),
            lanes_of([&](int l) { return P.radius[id[l]]; }),
            lanes_of([&](int l) { return P.mass[id[l]]; })};
      };
      const auto material = [&](int l) -> const PairMaterial& {  // one material: no look-up
        return nm == 1 ? pair_material_[0]
                       : pair_material_[size_t(P.material[owner[l]]) * nm +
                                        size_t(P.material[partner[l]])];
      };
      PairMaterialOf<Lanes> pm;
      pm.young_eff = lanes_of([&](int l) { return material(l).young_eff; });
      pm.shear_eff = lanes_of([&](int l) { return material(l).shear_eff; });
      pm.friction = lanes_of([&](int l) { return material(l).friction; });
      pm.yield_pressure = lanes_of([&](int l) { return material(l).yield_pressure; });
      pm.normal_stiffness = lanes_of([&](int l) { return material(l).normal_stiffness; });
      pm.restitution = lanes_of([&](int l) { return material(l).restitution; });
      ContactHistory<Dim, Lanes> h;
      ContactResult<Dim, Lanes> r;
      // The histories in and out of the lanes; the spare lanes of the last batch compute and
      // store exactly what the lane they copy does, so they are stored too (no test per lane).
      const auto each_history = [&](const auto& f) {
        [&]<size_t... L>(std::index_sequence<L...>) {
          for_each_member(f, h, pairs_.history[pair[L]]...);
        }(std::make_index_sequence<kLanes>());
      };
      each_history([](auto& lanes, const auto&... one) {
        const std::array<double, kLanes> values{double(one)...};
        lanes = lanes_of([&](int l) { return values[size_t(l)]; });
      });
      const Lanes dist2 = lanes_of([&](int l) { return touch[b + std::min(size_t(l), used - 1)].dist2; });
      touching_particle_contact(law, pm, body(owner), body(partner), dist2, Lanes(dt), h, r);
      each_history([](const auto& lanes, auto&... one) {
        int l = 0;
        ((one = std::remove_reference_t<decltype(one)>(lanes[l++])), ...);
      });
      for (int l = 0; l < int(used); ++l) {
        const size_t slot = first + b + size_t(l);
        for (int d = 0; d < Dim; ++d) contact_force_[slot][d] = r.force_on_1[d][l];
        if constexpr (Dim == 2) {
          contact_arm_[slot] = r.arm[l];
        } else {
          for (int d = 0; d < 3; ++d) contact_arm_[slot][d] = r.arm[d][l];
        }
        note_overlap(r.overlap[l], owner[l], partner[l]);
      }
    }
  } else {
    for (size_t e = 0; e < count; ++e) {
      if (e + kPrefetchAhead < count) prefetch_history(touch[e + kPrefetchAhead].pair);
      const TouchingPair& c = touch[e];
      const uint32_t i = c.owner, j = c.partner;
      const BodyState<Dim> bi{P.position[i], P.velocity[i], P.angular_velocity[i], P.radius[i],
                              P.mass[i]};
      const BodyState<Dim> bj{P.position[j], P.velocity[j], P.angular_velocity[j], P.radius[j],
                              P.mass[j]};
      ContactResult<Dim> r;
      touching_particle_contact(law,
                                pair_material_[size_t(P.material[i]) * nm + size_t(P.material[j])],
                                bi, bj, c.dist2, dt, pairs_.history[c.pair], r);
      contact_force_[first + e] = r.force_on_1;
      contact_arm_[first + e] = r.arm;
      note_overlap(r.overlap, i, j);
    }
  }
}

#define PFDEM_TOUCHING_PAIR_FORCES(DIM, MODEL)                                                \
  template void DemSystem<DIM>::touching_pair_forces<MODEL>(const MODEL&, uint32_t, size_t,     \
                                                            double&, size_t&);
PFDEM_TOUCHING_PAIR_FORCES(2, HertzMindlin)
PFDEM_TOUCHING_PAIR_FORCES(2, ThorntonNingMindlin)
PFDEM_TOUCHING_PAIR_FORCES(2, LinearSpringDashpotCoulomb)
PFDEM_TOUCHING_PAIR_FORCES(3, HertzMindlin)
PFDEM_TOUCHING_PAIR_FORCES(3, ThorntonNingMindlin)
PFDEM_TOUCHING_PAIR_FORCES(3, LinearSpringDashpotCoulomb)
#undef PFDEM_TOUCHING_PAIR_FORCES

}  // namespace pfdem::dem
