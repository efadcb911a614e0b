// Uniform staggered grid of the square duct (thesis §3.1.1, Table 3.1): nx × ny × nz pressure
// cells on lx × ly × lz, periodic in x, no-slip walls at y = 0, ly and z = 0, lz.
//
// Storage (the same for every field, so that one index function serves all of them and the CUDA
// kernels of gpu/ use it unchanged: the members are PFDEM_HD): a flat array with one halo layer on each side, i ∈ [-1, nx],
// j ∈ [-1, ny], k ∈ [-1, nz], x fastest. This is the thesis's 322 × 202 × 202 for 320 × 200 × 200.
//   p(i,j,k) at ((i+½)dx, (j+½)dy, (k+½)dz)   cells    i < nx, j < ny, k < nz
//   u(i,j,k) at ( i   dx, (j+½)dy, (k+½)dz)   x-faces  i < nx (periodic)
//   v(i,j,k) at ((i+½)dx,  j   dy, (k+½)dz)   y-faces  j = 0 and j = ny are walls (v = 0)
//   w(i,j,k) at ((i+½)dx, (j+½)dy,  k   dz)   z-faces  k = 0 and k = nz are walls (w = 0)
#pragma once

#include <cstddef>

#include "pfdem/core/host_device.hpp"

namespace pfdem::ch3 {

struct Grid {
  int nx = 0, ny = 0, nz = 0;        // pressure cells per direction
  double lx = 0, ly = 0, lz = 0;     // domain size [m]
  double dx = 0, dy = 0, dz = 0;     // cell size [m]
  double idx = 0, idy = 0, idz = 0;  // 1/dx, 1/dy, 1/dz: the kernels multiply, never divide

  Grid() = default;
  Grid(int nx_, int ny_, int nz_, double lx_, double ly_, double lz_)
      : nx(nx_), ny(ny_), nz(nz_), lx(lx_), ly(ly_), lz(lz_),
        dx(lx_ / nx_), dy(ly_ / ny_), dz(lz_ / nz_), idx(nx_ / lx_), idy(ny_ / ly_),
        idz(nz_ / lz_) {}

  // Padded extents and strides of the flat arrays.
  PFDEM_HD int sx() const { return nx + 2; }
  PFDEM_HD int sy() const { return ny + 2; }
  PFDEM_HD int sz() const { return nz + 2; }
  PFDEM_HD size_t stride_j() const { return size_t(sx()); }
  PFDEM_HD size_t stride_k() const { return size_t(sx()) * size_t(sy()); }
  PFDEM_HD size_t size() const { return size_t(sx()) * size_t(sy()) * size_t(sz()); }
  PFDEM_HD size_t cells() const { return size_t(nx) * size_t(ny) * size_t(nz); }
  // Index of (i, j, k), each of them in [-1, n].
  PFDEM_HD size_t at(int i, int j, int k) const {
    return size_t(i + 1) + stride_j() * size_t(j + 1) + stride_k() * size_t(k + 1);
  }
  PFDEM_HD double cell_volume() const { return dx * dy * dz; }
  // Face areas normal to x, y, z.
  PFDEM_HD double ax() const { return dy * dz; }
  PFDEM_HD double ay() const { return dx * dz; }
  PFDEM_HD double az() const { return dx * dy; }
};

// (a, b, c) of a flat index f = a + na(b + nb·c), in 32-bit arithmetic: on the GPU a 32-bit
// division costs a fraction of a 64-bit one, and the GPU solver requires < 2^32 points
// (gpu/gpu_dns.cu checks).
PFDEM_HD void split_index(size_t f, int na, int nb, int& a, int& b, int& c) {
  const unsigned u = unsigned(f), ua = unsigned(na), ub = unsigned(nb);
  const unsigned r = u / ua;
  a = int(u - r * ua);
  b = int(r % ub);
  c = int(r / ub);
}

}  // namespace pfdem::ch3
