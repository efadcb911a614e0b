#include "operators.hpp"

#include <algorithm>
#include <cmath>

namespace pfdem::ch3 {

namespace {

// Calls f(n) for every point of range r in the k-slab [k0, k1) ∩ r.
template <typename F>
void for_range(const Grid& g, const Range& r, int k0, int k1, F&& f) {
  for (int k = std::max(k0, r.k0); k < std::min(k1, r.k1); ++k)
    for (int j = r.j0; j < r.j1; ++j) {
      const size_t row = g.at(0, j, k);
      for (int i = r.i0; i < r.i1; ++i) f(row + size_t(i));
    }
}

}  // namespace

void apply_convection(const Grid& g, const Velocity& vel, Velocity& out, const Threads& threads) {
  const double *u = vel.u.data(), *v = vel.v.data(), *w = vel.w.data();
  threads.for_slabs(0, g.nz, [&](int, int k0, int k1) {
    for_range(g, u_range(g), k0, k1, [&](size_t n) { out.u[n] = convection_u(g, u, v, w, n); });
    for_range(g, v_range(g), k0, k1, [&](size_t n) { out.v[n] = convection_v(g, u, v, w, n); });
    for_range(g, w_range(g), k0, k1, [&](size_t n) { out.w[n] = convection_w(g, u, v, w, n); });
  });
}

void apply_laplacian(const Grid& g, const Velocity& vel, Velocity& out, const Threads& threads) {
  threads.for_slabs(0, g.nz, [&](int, int k0, int k1) {
    for_range(g, u_range(g), k0, k1, [&](size_t n) { out.u[n] = laplacian(g, vel.u.data(), n); });
    for_range(g, v_range(g), k0, k1, [&](size_t n) { out.v[n] = laplacian(g, vel.v.data(), n); });
    for_range(g, w_range(g), k0, k1, [&](size_t n) { out.w[n] = laplacian(g, vel.w.data(), n); });
  });
}

void apply_divergence(const Grid& g, const Velocity& vel, Field& div, const Threads& threads) {
  const double *u = vel.u.data(), *v = vel.v.data(), *w = vel.w.data();
  threads.for_slabs(0, g.nz, [&](int, int k0, int k1) {
    for_range(g, cell_range(g), k0, k1, [&](size_t n) { div[n] = divergence(g, u, v, w, n); });
  });
}

double inner_product(const Grid& g, const Velocity& a, const Velocity& b, const Threads& threads) {
  return g.cell_volume() * threads.sum(0, g.nz, [&](int k0, int k1) {
    double s = 0;
    for_range(g, u_range(g), k0, k1, [&](size_t n) { s += a.u[n] * b.u[n]; });
    for_range(g, v_range(g), k0, k1, [&](size_t n) { s += a.v[n] * b.v[n]; });
    for_range(g, w_range(g), k0, k1, [&](size_t n) { s += a.w[n] * b.w[n]; });
    return s;
  });
}

double kinetic_energy(const Grid& g, const Velocity& vel, const Threads& threads) {
  return 0.5 * inner_product(g, vel, vel, threads);
}

double max_divergence(const Grid& g, const Velocity& vel, const Threads& threads) {
  const double *u = vel.u.data(), *v = vel.v.data(), *w = vel.w.data();
  return threads.max(0, g.nz, [&](int k0, int k1) {
    double m = 0;
    for_range(g, cell_range(g), k0, k1,
              [&](size_t n) { m = std::max(m, std::abs(divergence(g, u, v, w, n))); });
    return m;
  });
}

double max_velocity(const Grid& g, const Velocity& vel, const Threads& threads) {
  return threads.max(0, g.nz, [&](int k0, int k1) {
    double m = 0;
    for_range(g, u_range(g), k0, k1, [&](size_t n) { m = std::max(m, std::abs(vel.u[n])); });
    for_range(g, v_range(g), k0, k1, [&](size_t n) { m = std::max(m, std::abs(vel.v[n])); });
    for_range(g, w_range(g), k0, k1, [&](size_t n) { m = std::max(m, std::abs(vel.w[n])); });
    return m;
  });
}

double convective_bound(const Grid& g, const Velocity& vel, const Threads& threads) {
  const double *u = vel.u.data(), *v = vel.v.data(), *w = vel.w.data();
  return threads.max(0, g.nz, [&](int k0, int k1) {
    double m = 0;
    for_range(g, cell_range(g), k0, k1,
              [&](size_t n) { m = std::max(m, convective_row_sum(g, u, v, w, n)); });
    return m;
  });
}

double diffusive_bound(const Grid& g, double nu) {
  return 4.0 * nu * (1.0 / (g.dx * g.dx) + 1.0 / (g.dy * g.dy) + 1.0 / (g.dz * g.dz));
}

}  // namespace pfdem::ch3
