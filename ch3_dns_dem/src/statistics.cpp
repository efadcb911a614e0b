#include "statistics.hpp"

#include <algorithm>
#include <cmath>

#include "pfdem/core/checkpoint.hpp"
#include "pfdem/core/errors.hpp"

namespace pfdem::ch3 {

double bulk_velocity(const Grid& g, const Velocity& vel, const Threads& threads) {
  const double sum = threads.sum(0, g.nz, [&](int k0, int k1) {
    double s = 0;
    for (int k = k0; k < k1; ++k)
      for (int j = 0; j < g.ny; ++j) {
        const double* row = vel.u.data() + g.at(0, j, k);
        for (int i = 0; i < g.nx; ++i) s += row[i];
      }
    return s;
  });
  return sum / double(g.cells());
}

double wall_shear(const Grid& g, const Velocity& vel, double nu, const Threads& threads) {
  const double sum = threads.sum(0, g.nz, [&](int k0, int k1) {
    double s = 0;
    for (int k = k0; k < k1; ++k)
      for (int i = 0; i < g.nx; ++i) {
        // y-walls (area dx·dz each)
        s += (vel.u[g.at(i, 0, k)] + vel.u[g.at(i, g.ny - 1, k)]) * 2.0 / g.dy * g.dx * g.dz;
      }
    return s;
  });
  const double sum_z = threads.sum(0, g.ny, [&](int j0, int j1) {
    double s = 0;
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i < g.nx; ++i)
        s += (vel.u[g.at(i, j, 0)] + vel.u[g.at(i, j, g.nz - 1)]) * 2.0 / g.dz * g.dx * g.dy;
    return s;
  });
  const double area = 2.0 * g.lx * (g.ly + g.lz);
  return nu * (sum + sum_z) / area;
}

DuctStatistics::DuctStatistics(const Grid& g, double nu, std::vector<std::array<double, 2>> probes)
    : g_(g), nu_(nu), probes_(std::move(probes)) {
  const size_t n = size_t(g.ny) * size_t(g.nz);
  for (auto* v : {&su_, &sv_, &sw_, &suu_, &svv_, &sww_, &suv_, &suw_, &svw_}) v->assign(n, 0.0);
  for (const auto& p : probes_) {
    const int j = std::clamp(int(std::lround(p[0] * g.ny - 0.5)), 0, g.ny - 1);
    const int k = std::clamp(int(std::lround(p[1] * g.nz - 0.5)), 0, g.nz - 1);
    probe_cells_.push_back({j, k});
  }
  corr_.assign(probes_.size() * size_t(g.nx / 2 + 1), 0.0);
  probe_sum_.assign(probes_.size(), 0.0);
}

void DuctStatistics::sample(const Velocity& vel, const Threads& threads) {
  const Grid& g = g_;
  const size_t sk = g.stride_k();
  threads.for_slabs(0, g.nz, [&](int, int k0, int k1) {
    for (int k = k0; k < k1; ++k)
      for (int j = 0; j < g.ny; ++j) {
        double a[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
        for (int i = 0; i < g.nx; ++i) {
          double c[3];
          cell_centred_velocity(g, vel.u.data(), vel.v.data(), vel.w.data(), g.at(i, j, k), c);
          const double u = c[0], v = c[1], w = c[2];
          a[0] += u, a[1] += v, a[2] += w;
          a[3] += u * u, a[4] += v * v, a[5] += w * w;
          a[6] += u * v, a[7] += u * w, a[8] += v * w;
        }
        const size_t c = size_t(j) + size_t(g.ny) * size_t(k);
        su_[c] += a[0], sv_[c] += a[1], sw_[c] += a[2];
        suu_[c] += a[3], svv_[c] += a[4], sww_[c] += a[5];
        suv_[c] += a[6], suw_[c] += a[7], svw_[c] += a[8];
      }
  });
  const int lags = g.nx / 2 + 1;
  std::vector<double> w(size_t(g.nx));
  for (size_t p = 0; p < probes_.size(); ++p) {
    const auto [j, k] = probe_cells_[p];
    for (int i = 0; i < g.nx; ++i) {
      const size_t n = g.at(i, j, k);
      w[size_t(i)] = 0.5 * (vel.w[n] + vel.w[n + sk]);
      probe_sum_[p] += w[size_t(i)];
    }
    for (int d = 0; d < lags; ++d) {
      double s = 0;
      for (int i = 0; i < g.nx; ++i) s += w[size_t(i)] * w[size_t((i + d) % g.nx)];
      corr_[p * size_t(lags) + size_t(d)] += s;
    }
  }
  wall_sum_ += wall_shear(g, vel, nu_, threads);
  bulk_sum_ += bulk_velocity(g, vel, threads);
  ++samples_;
}

CrossSection DuctStatistics::raw() const {
  CrossSection s;
  const double inv = samples_ ? 1.0 / (double(samples_) * g_.nx) : 0.0;
  const size_t n = su_.size();
  for (auto* v : {&s.U, &s.V, &s.W, &s.uu, &s.vv, &s.ww, &s.uv, &s.uw, &s.vw}) v->resize(n);
  for (size_t c = 0; c < n; ++c) {
    s.U[c] = su_[c] * inv, s.V[c] = sv_[c] * inv, s.W[c] = sw_[c] * inv;
    s.uu[c] = suu_[c] * inv - s.U[c] * s.U[c];
    s.vv[c] = svv_[c] * inv - s.V[c] * s.V[c];
    s.ww[c] = sww_[c] * inv - s.W[c] * s.W[c];
    s.uv[c] = suv_[c] * inv - s.U[c] * s.V[c];
    s.uw[c] = suw_[c] * inv - s.U[c] * s.W[c];
    s.vw[c] = svw_[c] * inv - s.V[c] * s.W[c];
  }
  return s;
}

CrossSection DuctStatistics::quadrant_averaged() const {
  const CrossSection r = raw();
  CrossSection s = r;
  const int ny = g_.ny, nz = g_.nz;
  auto at = [ny](int j, int k) { return size_t(j) + size_t(ny) * size_t(k); };
  // Images (j,k), (J,k), (j,K), (J,K) with J = ny−1−j, K = nz−1−k and the parity of each field
  // under the reflections y → h−y (sy) and z → h−z (sz).
  auto fold = [&](const std::vector<double>& f, std::vector<double>& out, double sy, double sz) {
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j) {
        const int J = ny - 1 - j, K = nz - 1 - k;
        out[at(j, k)] = 0.25 * (f[at(j, k)] + sy * f[at(J, k)] + sz * f[at(j, K)] +
                                sy * sz * f[at(J, K)]);
      }
  };
  fold(r.U, s.U, 1, 1);
  fold(r.V, s.V, -1, 1);
  fold(r.W, s.W, 1, -1);
  fold(r.uu, s.uu, 1, 1);
  fold(r.vv, s.vv, 1, 1);
  fold(r.ww, s.ww, 1, 1);
  fold(r.uv, s.uv, -1, 1);
  fold(r.uw, s.uw, 1, -1);
  fold(r.vw, s.vw, -1, -1);
  return s;
}

std::vector<std::vector<double>> DuctStatistics::two_point() const {
  const int lags = g_.nx / 2 + 1;
  std::vector<std::vector<double>> r(probes_.size(), std::vector<double>(size_t(lags), 0.0));
  if (!samples_) return r;
  const double n = double(samples_) * g_.nx;
  for (size_t p = 0; p < probes_.size(); ++p) {
    const double mean = probe_sum_[p] / n;
    const double var = corr_[p * size_t(lags)] / n - mean * mean;
    for (int d = 0; d < lags; ++d)
      r[p][size_t(d)] = (corr_[p * size_t(lags) + size_t(d)] / n - mean * mean) / var;
  }
  return r;
}

void DuctStatistics::save(CheckpointWriter& out) const {
  out.put(samples_);
  out.put(wall_sum_);
  out.put(bulk_sum_);
  for (const auto* v : {&su_, &sv_, &sw_, &suu_, &svv_, &sww_, &suv_, &suw_, &svw_, &corr_,
                        &probe_sum_})
    out.put_vector(*v);
}

void DuctStatistics::load(CheckpointReader& in) {
  samples_ = in.get<long long>();
  wall_sum_ = in.get<double>();
  bulk_sum_ = in.get<double>();
  for (auto* v : {&su_, &sv_, &sw_, &suu_, &svv_, &sww_, &suv_, &suw_, &svw_, &corr_, &probe_sum_}) {
    const size_t expected = v->size();
    *v = in.get_vector<double>();
    if (v->size() != expected)
      throw InputError("--restart", in.file().string(), "statistics of the same grid and probes");
  }
}

std::vector<double> profile_at(const Grid& g, const std::vector<double>& f, double z_over_h) {
  const double s = std::clamp(z_over_h * g.nz - 0.5, 0.0, double(g.nz - 1));
  const int k0 = std::min(int(s), g.nz - 2);
  const double t = s - k0;
  std::vector<double> p(size_t(g.ny));
  for (int j = 0; j < g.ny; ++j)
    p[size_t(j)] = (1 - t) * f[size_t(j) + size_t(g.ny) * size_t(k0)] +
                   t * f[size_t(j) + size_t(g.ny) * size_t(k0 + 1)];
  return p;
}

}  // namespace pfdem::ch3
