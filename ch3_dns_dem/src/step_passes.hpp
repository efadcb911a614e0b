// The passes of the GPU time step (gpu/gpu_dns.cu) other than the transforms, each a small struct
// with the number of points it covers and a PFDEM_HD body for one point: the CUDA kernels launch
// them one thread per point, and tests/ch3_dns_dem replays them on the CPU in a loop (same code,
// same index ranges) against FractionalStep. The arithmetic is the CPU solver's: the operators of
// operators.hpp and the one-leg update of time_integration.hpp; the boundary conditions are
// fields.cpp's, split into three passes in its order (each pass reads nothing the same pass
// writes): normal velocity zero on the walls; the ghosts −φ behind the y- and z-walls (disjoint
// ghosts, no ghost read); the periodic x copies of every row, ghost rows included.
#pragma once

#include <algorithm>

#include "dct.hpp"
#include "grid.hpp"
#include "operators.hpp"
#include "pfdem/core/host_device.hpp"
#include "time_integration.hpp"

namespace pfdem::ch3 {

// Decomposes a cell index c = i + nx(j + ny k).
PFDEM_HD void cell_ijk(const Grid& g, size_t c, int& i, int& j, int& k) {
  split_index(c, g.nx, g.ny, i, j, k);
}

// v = 0 on the y-walls (i, k), w = 0 on the z-walls (i, j).
struct WallNormalZero {
  Grid g;
  double *v, *w;
  size_t count() const { return std::max(size_t(g.nx) * g.nz, size_t(g.nx) * g.ny); }
  PFDEM_HD void operator()(size_t c) const {
    if (c < size_t(g.nx) * g.nz) {
      const int i = int(c % g.nx), k = int(c / g.nx);
      v[g.at(i, 0, k)] = 0.0;
      v[g.at(i, g.ny, k)] = 0.0;
    }
    if (c < size_t(g.nx) * g.ny) {
      const int i = int(c % g.nx), j = int(c / g.nx);
      w[g.at(i, j, 0)] = 0.0;
      w[g.at(i, j, g.nz)] = 0.0;
    }
  }
};

// Ghosts −φ of the tangential components behind the y-walls (i, k ≤ nz) and the z-walls (i, j ≤
// ny).
struct WallGhosts {
  Grid g;
  double *u, *v, *w;
  size_t count() const { return std::max(size_t(g.nx) * (g.nz + 1), size_t(g.nx) * (g.ny + 1)); }
  PFDEM_HD void operator()(size_t c) const {
    if (c < size_t(g.nx) * (g.nz + 1)) {
      const int i = int(c % g.nx), k = int(c / g.nx);
      if (k < g.nz) {
        u[g.at(i, -1, k)] = -u[g.at(i, 0, k)];
        u[g.at(i, g.ny, k)] = -u[g.at(i, g.ny - 1, k)];
      }
      w[g.at(i, -1, k)] = -w[g.at(i, 0, k)];
      w[g.at(i, g.ny, k)] = -w[g.at(i, g.ny - 1, k)];
    }
    if (c < size_t(g.nx) * (g.ny + 1)) {
      const int i = int(c % g.nx), j = int(c / g.nx);
      if (j < g.ny) {
        u[g.at(i, j, -1)] = -u[g.at(i, j, 0)];
        u[g.at(i, j, g.nz)] = -u[g.at(i, j, g.nz - 1)];
      }
      v[g.at(i, j, -1)] = -v[g.at(i, j, 0)];
      v[g.at(i, j, g.nz)] = -v[g.at(i, j, g.nz - 1)];
    }
  }
};

// Periodic copies i = −1 ← nx−1, i = nx ← 0 on every row (j, k) ∈ [−1, ny] × [−1, nz].
struct PeriodicX {
  Grid g;
  double *u, *v, *w;
  size_t count() const { return size_t(g.sy()) * g.sz(); }
  PFDEM_HD void operator()(size_t c) const {
    const int j = int(c % g.sy()) - 1, k = int(c / g.sy()) - 1;
    const size_t first = g.at(0, j, k), last = g.at(g.nx - 1, j, k);
    u[first - 1] = u[last], u[last + 1] = u[first];
    v[first - 1] = v[last], v[last + 1] = v[first];
    w[first - 1] = w[last], w[last + 1] = w[first];
  }
};

// u* on the whole padded arrays (the halo rules are linear).
struct Extrapolate {
  size_t points;
  OneLegStep s;
  const double *u, *v, *w, *ou, *ov, *ow;
  double *su, *sv, *sw;
  size_t count() const { return points; }
  PFDEM_HD void operator()(size_t n) const {
    su[n] = one_leg_extrapolate(s, u[n], ou[n]);
    sv[n] = one_leg_extrapolate(s, v[n], ov[n]);
    sw[n] = one_leg_extrapolate(s, w[n], ow[n]);
  }
};

// Predictor u^p = (−a₀uⁿ − a₋₁uⁿ⁻¹ + h(R(u*) + f))/a₁, written over uⁿ⁻¹, on the unknowns.
struct Predictor {
  Grid g;
  OneLegStep s;
  double nu, fx;
  const double *su, *sv, *sw, *u, *v, *w;
  double *ou, *ov, *ow;
  size_t count() const { return g.cells(); }
  PFDEM_HD void operator()(size_t c) const {
    int i, j, k;
    cell_ijk(g, c, i, j, k);
    const size_t n = g.at(i, j, k);
    const double ru = -convection_u(g, su, sv, sw, n) + nu * laplacian(g, su, n) + fx;
    ou[n] = one_leg_predict(s, u[n], ou[n], ru);
    if (j > 0) {
      const double rv = -convection_v(g, su, sv, sw, n) + nu * laplacian(g, sv, n);
      ov[n] = one_leg_predict(s, v[n], ov[n], rv);
    }
    if (k > 0) {
      const double rw = -convection_w(g, su, sv, sw, n) + nu * laplacian(g, sw, n);
      ow[n] = one_leg_predict(s, w[n], ow[n], rw);
    }
  }
};

// Right-hand side of Eq. 3.3, div_h u^p, stored z-reordered for the DCT-II in z (layout A of
// poisson_passes.hpp): a[i + nx(j + ny m)] = div(i, j, perm_z(m)).
struct DivergenceReordered {
  Grid g;
  const double *u, *v, *w;
  double* a;
  size_t count() const { return g.cells(); }
  PFDEM_HD void operator()(size_t c) const {
    int i, j, m;
    cell_ijk(g, c, i, j, m);
    a[c] = divergence(g, u, v, w, g.at(i, j, makhoul_perm(m, g.nz)));
  }
};

// u ← u − grad_h p on the unknowns (p on the cells, i + nx(j + ny k)).
struct Correct {
  Grid g;
  const double* p;
  double *u, *v, *w;
  size_t count() const { return g.cells(); }
  PFDEM_HD void operator()(size_t c) const {
    int i, j, k;
    cell_ijk(g, c, i, j, k);
    const size_t n = g.at(i, j, k);
    const size_t west = i > 0 ? c - 1 : c + size_t(g.nx - 1);
    u[n] -= (p[c] - p[west]) / g.dx;
    if (j > 0) v[n] -= (p[c] - p[c - size_t(g.nx)]) / g.dy;
    if (k > 0) w[n] -= (p[c] - p[c - size_t(g.nx) * g.ny]) / g.dz;
  }
};

struct Scale {
  size_t points;
  double factor;
  double* p;
  size_t count() const { return points; }
  PFDEM_HD void operator()(size_t c) const { p[c] *= factor; }
};

}  // namespace pfdem::ch3
