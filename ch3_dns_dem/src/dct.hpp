// The index algebra of the Poisson solver's transforms (poisson.hpp), written once for the FFTW
// solver, its unit test and the cuFFT solver (gpu/gpu_dns.cu).
//
// DCT-II and DCT-III of length N from an N-point complex FFT (Makhoul, IEEE Trans. ASSP 28,
// 1980), in FFTW's unnormalised conventions (REDFT10 / REDFT01):
//   REDFT10  Y_k = 2 Σ_n x_n cos(πk(2n+1)/(2N)):   v_m = x_{perm(m)},  V = FFT(v),
//            Y_k = 2 Re(e^{−iπk/(2N)} V_k)  (V_k = conj(V_{N−k}) for k > N/2: a real FFT suffices);
//   REDFT01  y_n = X_0 + 2 Σ_{k≥1} X_k cos(πk(2n+1)/(2N)):   Z_k = e^{iπk/(2N)} (X_k − i X_{N−k})
//            (X_N = 0) is Hermitian, v = unnormalised inverse real FFT of Z_0 … Z_{N/2},
//            y_{perm(m)} = v_m.
// perm takes the even samples forwards and the odd ones backwards: perm(m) = 2m for m < N/2,
// 2(N−1−m)+1 otherwise; any N.
#pragma once

#include <cmath>
#include <numbers>

#include "pfdem/core/host_device.hpp"

namespace pfdem::ch3 {

// Source index of the m-th reordered sample.
PFDEM_HD int makhoul_perm(int m, int n) { return 2 * m < n ? 2 * m : 2 * (n - 1 - m) + 1; }
// Its inverse: the position m of sample j in the reordered sequence.
PFDEM_HD int makhoul_inverse_perm(int j, int n) { return j % 2 == 0 ? j / 2 : n - 1 - (j - 1) / 2; }

// Twiddle e^{−iπk/(2N)} as (cos, sin) of πk/(2N); computed on the host (tables for the device).
inline void makhoul_twiddle(int k, int n, double& c, double& s) {
  const double a = std::numbers::pi * k / (2.0 * n);
  c = std::cos(a);
  s = std::sin(a);
}

// DCT-II output from V_k = (vr, vi): 2 Re(e^{−iθ}V) = 2(c·vr + s·vi), (c, s) = (cos θ, sin θ).
PFDEM_HD double makhoul_dct2_value(double c, double s, double vr, double vi) {
  return 2.0 * (c * vr + s * vi);
}
// DCT-III input Z_k = e^{iθ}(X_k − i X_{N−k}) = (c x + s y) + i(s x − c y), x = X_k, y = X_{N−k}.
PFDEM_HD void makhoul_dct3_input(double c, double s, double x, double y, double& zr, double& zi) {
  zr = c * x + s * y;
  zi = s * x - c * y;
}

// Eigenvalue of the second difference (1/Δ²)(φ_{i+1} − 2φ_i + φ_{i−1}) for mode m of n cells:
// periodic (Fourier mode m) −(4/Δ²) sin²(πm/n), Neumann (cosine mode m) −(4/Δ²) sin²(πm/(2n)).
inline double second_difference_eigenvalue(int m, int n, double h, bool periodic) {
  const double s = std::sin(std::numbers::pi * m / (periodic ? n : 2.0 * n));
  return -4.0 * s * s / (h * h);
}

}  // namespace pfdem::ch3
