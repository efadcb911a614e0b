// State a contact carries from step to step (kept per pair across neighbour-list rebuilds and
// reset when the bodies separate). One plain struct for all laws, so the CPU and GPU simulators
// store and copy it the same way. T = Lanes (pfdem/core/lanes.hpp): the histories of a batch of
// contacts, one per lane, while the CPU evaluates them together (the branch is then a double).
#pragma once

#include <cstdint>
#include <tuple>
#include <type_traits>

#include "pfdem/core/vec.hpp"

namespace pfdem::dem {

template <int Dim, class T = double>
struct ContactHistory {
  static constexpr int Dimension = Dim;
  using Branch = std::conditional_t<std::is_same_v<T, double>, int64_t, T>;
  // Tangential force T (in the direction of the relative tangential displacement of body 1).
  Vec<Dim, T> tangential_force = Vec<Dim, T>::Zero();
  // Thornton–Yin loading history along `axis`: reversal forces T*, T** and the branch.
  Vec<Dim, T> axis = Vec<Dim, T>::Zero();
  T reversal_force = 0;        // T*
  T rereversal_force = 0;      // T**
  T axis_sign = 1;             // direction of the last virgin loading along axis
  Branch branch = 0;           // 0 loading, 1 unloading, 2 reloading (64-bit: no padding in 3D)
  T normal_force_prev = 0;     // N of the previous step (ΔN)
  // Thornton–Ning plastic history.
  T max_overlap = 0;
  T max_normal_force = 0;

  PFDEM_HD auto active() const { return normal_force_prev > 0 || max_overlap > 0; }

  // The same history seen with bodies 1 and 2 swapped: the vectors of body 1's frame change
  // sign (the normal, the relative displacement and T all do), the scalars along them do not.
  ContactHistory mirrored() const {
    ContactHistory h = *this;
    h.tangential_force = -tangential_force;
    h.axis = -axis;
    return h;
  }
};

// Calls f(h.member...) for every stored number of the histories h..., vector components one
// by one: how the CPU moves contacts into and out of SIMD lanes, and the GPU compares them.
template <class F, class... H>
PFDEM_HD void for_each_member(const F& f, H&... h) {
  constexpr int dim = int(std::tuple_element_t<0, std::tuple<H...>>::Dimension);
  for (int d = 0; d < dim; ++d) {
    f(h.tangential_force[d]...);
    f(h.axis[d]...);
  }
  f(h.reversal_force...);
  f(h.rereversal_force...);
  f(h.axis_sign...);
  f(h.branch...);
  f(h.normal_force_prev...);
  f(h.max_overlap...);
  f(h.max_normal_force...);
}

}  // namespace pfdem::dem
