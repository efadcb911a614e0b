// The passes of the cuFFT Poisson solver (gpu/gpu_dns.cu) between its real transforms, as PFDEM_HD
// point functions of the output index: the CUDA kernels call them, and tests/ch3_dns_dem replays
// the whole pipeline on the CPU with FFTW's strided transforms in their place (same layouts), so
// the index algebra is checked against PoissonSolver without a GPU.
//
// Pipeline for L p = rhs (poisson.hpp): the separable {FFT in x, DCT-II in y, z}, DCT by
// Makhoul's reorder + real FFT + twiddle (dct.hpp). Layouts, i fastest everywhere (coalesced):
//   A  = i + nx(j + ny m)    real, z reordered (m) or z cosine modes — before/after the z FFTs
//   B  = i + nx(q + nz m)    real, z modes q, y reordered (m)        — before/after the y FFTs
//   C  = i + nx(l + ny q)    real, y modes l, z modes q              — before/after the x FFTs
//   c1 = i + nx(j + ny q), q ≤ nz/2;  c2 = i + nx(q + nz l), l ≤ ny/2;  c3 = m + (nx/2+1)(l + ny q)
// The z transform is a batch of nx·ny lines of stride nx·ny (the batch index i + nx·j contiguous),
// the y transform nx·nz lines of stride nx·nz, the x transform ny·nz contiguous rows.
//   forward:  rhs →(reorder_z) A →(D2Z z) c1 →(dct2_z_finish) B →(D2Z y) c2 →(dct2_y_finish) C
//             →(D2Z x) c3 →(divide)
//   backward: c3 →(Z2D x) C →(dct3_y_prepare) c2 →(Z2D y) B →(dct3_z_prepare) c1 →(Z2D z) A
//             →(dct3_z_finish) p
#pragma once

#include "dct.hpp"
#include "grid.hpp"
#include "pfdem/core/host_device.hpp"

namespace pfdem::ch3 {

// Layout-compatible with cufftDoubleComplex and fftw_complex.
struct alignas(16) Complex {
  double x, y;
};

// Twiddle tables cos/sin(πk/(2N)), k < N (dct.hpp makhoul_twiddle).
struct Twiddles {
  const double *c, *s;
};

// Eigenvalue tables of the second differences: x for the nx/2+1 Fourier modes, y, z cosines.
struct Eigenvalues {
  const double *x, *y, *z;
};

// c = i + nx(j + ny m) → A[c] = rhs(i, j, perm_z(m)); rhs in the cell layout i + nx(j + ny k).
PFDEM_HD void reorder_z_at(const Grid& g, const double* rhs, double* a, size_t c) {
  int i, j, m;
  split_index(c, g.nx, g.ny, i, j, m);
  a[c] = rhs[size_t(i) + size_t(g.nx) * (size_t(j) + size_t(g.ny) * size_t(makhoul_perm(m, g.nz)))];
}

// c = i + nx(q + nz m) → B[c] = DCT-II_z(i, perm_y(m), q).
PFDEM_HD void dct2_z_finish_at(const Grid& g, Twiddles tz, const Complex* c1, double* b, size_t c) {
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  int i, q, m;
  split_index(c, nx, nz, i, q, m);
  const size_t line = size_t(i) + size_t(nx) * size_t(makhoul_perm(m, ny));
  const bool direct = 2 * q <= nz;
  const Complex v = c1[line + size_t(nx) * size_t(ny) * size_t(direct ? q : nz - q)];
  b[c] = makhoul_dct2_value(tz.c[q], tz.s[q], v.x, direct ? v.y : -v.y);
}

// c = i + nx(l + ny q) → C[c] = DCT-II_y(i, l, q).
PFDEM_HD void dct2_y_finish_at(const Grid& g, Twiddles ty, const Complex* c2, double* out,
                               size_t c) {
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  int i, l, q;
  split_index(c, nx, ny, i, l, q);
  const bool direct = 2 * l <= ny;
  const Complex v = c2[size_t(i) + size_t(nx) * size_t(q) +
                       size_t(nx) * size_t(nz) * size_t(direct ? l : ny - l)];
  out[c] = makhoul_dct2_value(ty.c[l], ty.s[l], v.x, direct ? v.y : -v.y);
}

// c = m + (nx/2+1)(l + ny q): division by λ (poisson.cpp solve(); λ = 0 only for the mean mode).
PFDEM_HD void divide_at(const Grid& g, Eigenvalues e, double norm, Complex* c3, size_t c) {
  const int mx = g.nx / 2 + 1;
  int m, l, q;
  split_index(c, mx, g.ny, m, l, q);
  const double eyz = e.y[l] + e.z[q];
  const double lambda = e.x[m] + eyz;
  Complex z = c3[c];
  z.x = lambda < 0.0 ? z.x * norm / lambda : 0.0;
  z.y = lambda < 0.0 ? z.y * norm / lambda : 0.0;
  c3[c] = z;
}

// c = i + nx(q + nz l), l ≤ ny/2 → c2[c] = e^{iπl/(2ny)}(X_l − iX_{ny−l}), X = C[i, ·, q].
PFDEM_HD void dct3_y_prepare_at(const Grid& g, Twiddles ty, const double* in, Complex* c2,
                                size_t c) {
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  int i, q, l;
  split_index(c, nx, nz, i, q, l);
  const size_t col = size_t(i) + size_t(nx) * size_t(ny) * size_t(q);
  const double x = in[col + size_t(nx) * size_t(l)];
  const double y = l == 0 ? 0.0 : in[col + size_t(nx) * size_t(ny - l)];
  Complex z;
  makhoul_dct3_input(ty.c[l], ty.s[l], x, y, z.x, z.y);
  c2[c] = z;
}

// c = i + nx(j + ny q), q ≤ nz/2: DCT-III in y finished (y_{perm(m)} = v_m) and DCT-III in z
// prepared: c1[c] = e^{iπq/(2nz)}(X_q − iX_{nz−q}), X_q = B[i, q, perm⁻¹_y(j)].
PFDEM_HD void dct3_z_prepare_at(const Grid& g, Twiddles tz, const double* b, Complex* c1,
                                size_t c) {
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  int i, j, q;
  split_index(c, nx, ny, i, j, q);
  const size_t col = size_t(i) + size_t(nx) * size_t(nz) * size_t(makhoul_inverse_perm(j, ny));
  const double x = b[col + size_t(nx) * size_t(q)];
  const double y = q == 0 ? 0.0 : b[col + size_t(nx) * size_t(nz - q)];
  Complex z;
  makhoul_dct3_input(tz.c[q], tz.s[q], x, y, z.x, z.y);
  c1[c] = z;
}

// c = i + nx(j + ny k) → p[c] = A[i, j, perm⁻¹_z(k)] (DCT-III in z finished).
PFDEM_HD void dct3_z_finish_at(const Grid& g, const double* a, double* p, size_t c) {
  int i, j, k;
  split_index(c, g.nx, g.ny, i, j, k);
  p[c] = a[size_t(i) +
           size_t(g.nx) * (size_t(j) + size_t(g.ny) * size_t(makhoul_inverse_perm(k, g.nz)))];
}

// The passes as launchable structs: number of output points and the body for one point.
struct ReorderZ {
  Grid g;
  const double* rhs;
  double* a;
  size_t count() const { return g.cells(); }
  PFDEM_HD void operator()(size_t c) const { reorder_z_at(g, rhs, a, c); }
};
struct Dct2ZFinish {
  Grid g;
  Twiddles t;
  const Complex* in;
  double* out;
  size_t count() const { return g.cells(); }
  PFDEM_HD void operator()(size_t c) const { dct2_z_finish_at(g, t, in, out, c); }
};
struct Dct2YFinish {
  Grid g;
  Twiddles t;
  const Complex* in;
  double* out;
  size_t count() const { return g.cells(); }
  PFDEM_HD void operator()(size_t c) const { dct2_y_finish_at(g, t, in, out, c); }
};
struct Divide {
  Grid g;
  Eigenvalues e;
  double norm;
  Complex* c3;
  size_t count() const { return size_t(g.nx / 2 + 1) * g.ny * g.nz; }
  PFDEM_HD void operator()(size_t c) const { divide_at(g, e, norm, c3, c); }
};
struct Dct3YPrepare {
  Grid g;
  Twiddles t;
  const double* in;
  Complex* out;
  size_t count() const { return size_t(g.nx) * g.nz * (g.ny / 2 + 1); }
  PFDEM_HD void operator()(size_t c) const { dct3_y_prepare_at(g, t, in, out, c); }
};
struct Dct3ZPrepare {
  Grid g;
  Twiddles t;
  const double* in;
  Complex* out;
  size_t count() const { return size_t(g.nx) * g.ny * (g.nz / 2 + 1); }
  PFDEM_HD void operator()(size_t c) const { dct3_z_prepare_at(g, t, in, out, c); }
};
struct Dct3ZFinish {
  Grid g;
  const double* in;
  double* p;
  size_t count() const { return g.cells(); }
  PFDEM_HD void operator()(size_t c) const { dct3_z_finish_at(g, in, p, c); }
};

}  // namespace pfdem::ch3
