// Tests of ch3_dns_dem/src/dct.hpp, the index algebra of the cuFFT Poisson solver, on the CPU:
// DCT-II and DCT-III built by Makhoul's reorder + real FFT + twiddle (FFTW's r2c/c2r as the
// FFT) equal FFTW's REDFT10 / REDFT01 to round-off, for even and odd lengths.
#include "dct.hpp"

#include <fftw3.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "pfdem/core/rng.hpp"

namespace pfdem::ch3 {
namespace {

std::vector<double> fftw_r2r(std::vector<double> x, fftw_r2r_kind kind) {
  const int n = int(x.size());
  fftw_plan plan = fftw_plan_r2r_1d(n, x.data(), x.data(), kind, FFTW_ESTIMATE);
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  return x;
}

// DCT-II as the GPU does it: v_m = x_{perm(m)}, V = real FFT(v), Y_k = 2 Re(e^{−iπk/2N} V_k).
std::vector<double> makhoul_dct2(const std::vector<double>& x) {
  const int n = int(x.size());
  std::vector<double> v(x.size());
  for (int m = 0; m < n; ++m) v[size_t(m)] = x[size_t(makhoul_perm(m, n))];
  std::vector<std::complex<double>> V(size_t(n / 2 + 1));
  fftw_plan plan =
      fftw_plan_dft_r2c_1d(n, v.data(), reinterpret_cast<fftw_complex*>(V.data()), FFTW_ESTIMATE);
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  std::vector<double> y(x.size());
  for (int k = 0; k < n; ++k) {
    const bool direct = 2 * k <= n;
    const std::complex<double> z = direct ? V[size_t(k)] : std::conj(V[size_t(n - k)]);
    double c, s;
    makhoul_twiddle(k, n, c, s);
    y[size_t(k)] = makhoul_dct2_value(c, s, z.real(), z.imag());
  }
  return y;
}

// DCT-III: Z_k = e^{iπk/2N}(X_k − iX_{N−k}) for k ≤ N/2, v = inverse real FFT, y_{perm(m)} = v_m.
std::vector<double> makhoul_dct3(const std::vector<double>& x) {
  const int n = int(x.size());
  std::vector<std::complex<double>> Z(size_t(n / 2 + 1));
  for (int k = 0; k <= n / 2; ++k) {
    double c, s, zr, zi;
    makhoul_twiddle(k, n, c, s);
    makhoul_dct3_input(c, s, x[size_t(k)], k == 0 ? 0.0 : x[size_t(n - k)], zr, zi);
    Z[size_t(k)] = {zr, zi};
  }
  std::vector<double> v(x.size());
  fftw_plan plan =
      fftw_plan_dft_c2r_1d(n, reinterpret_cast<fftw_complex*>(Z.data()), v.data(), FFTW_ESTIMATE);
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  std::vector<double> y(x.size());
  for (int m = 0; m < n; ++m) y[size_t(makhoul_perm(m, n))] = v[size_t(m)];
  return y;
}

double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0, s = 0;
  for (size_t i = 0; i < a.size(); ++i)
    d = std::max(d, std::abs(a[i] - b[i])), s = std::max(s, std::abs(b[i]));
  return d / s;
}

TEST(Ch3Dct, PermutationIsABijection) {
  for (int n : {1, 2, 7, 8, 200, 201})
    for (int m = 0; m < n; ++m) {
      const int j = makhoul_perm(m, n);
      ASSERT_GE(j, 0);
      ASSERT_LT(j, n);
      EXPECT_EQ(makhoul_inverse_perm(j, n), m) << "n = " << n;
    }
}

TEST(Ch3Dct, MakhoulDctEqualsFftwRedftToRoundOff) {
  Rng rng(3);
  for (int n : {2, 7, 8, 13, 200, 201}) {
    std::vector<double> x(static_cast<size_t>(n));
    for (auto& e : x) e = rng.uniform(-1.0, 1.0);
    const double e2 = max_relative_difference(makhoul_dct2(x), fftw_r2r(x, FFTW_REDFT10));
    const double e3 = max_relative_difference(makhoul_dct3(x), fftw_r2r(x, FFTW_REDFT01));
    std::printf("N = %3d: DCT-II vs REDFT10 %.2e, DCT-III vs REDFT01 %.2e (max relative)\n", n, e2,
                e3);
    EXPECT_LT(e2, 1e-13);
    EXPECT_LT(e3, 1e-13);
  }
}

}  // namespace
}  // namespace pfdem::ch3
