// Flow statistics of the duct (thesis §3.2.2, Fig. 3.2b–3.7, Table 3.2): means and second moments
// of the cell-centred velocity accumulated over x and time, folded over the four quadrants with the
// symmetry signs (y → h−y flips V, z → h−z flips W); streamwise two-point correlations R_ww at
// probe points (Fig. 3.3); wall shear (friction velocity) and bulk velocity.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "fields.hpp"
#include "pfdem/core/host_device.hpp"

namespace pfdem {
class CheckpointWriter;
class CheckpointReader;
}  // namespace pfdem

namespace pfdem::ch3 {

// Instantaneous bulk velocity: mean of u over the unknowns [m/s].
double bulk_velocity(const Grid& g, const Velocity& vel, const Threads& threads);
// Instantaneous wall shear stress over density averaged over the four walls, ν ∂u/∂n with
// ∂u/∂n = u_first/(Δ/2) (the ghost −u makes this the discrete wall flux of D) [m²/s²].
double wall_shear(const Grid& g, const Velocity& vel, double nu, const Threads& threads);

// The scalars of one row of series/history.csv, computed by the CPU (output.cpp) or the GPU solver.
struct HistoryValues {
  double time = 0, dt = 0, kappa = 0;  // [s], [s], -
  double bulk_velocity = 0;            // [m/s]
  double wall_shear = 0;               // perimeter mean τ_w/ρ [m²/s²]
  double kinetic_energy = 0;           // ½uᵀΩu over the unknowns [m⁵/s²]
  double max_divergence = 0;           // [1/s]
  double max_velocity = 0;             // [m/s]
};

// Cell-centred velocity at cell n: the mean of the two faces of each component.
PFDEM_HD void cell_centred_velocity(const Grid& g, const double* u, const double* v,
                                    const double* w, size_t n, double c[3]) {
  c[0] = 0.5 * (u[n] + u[n + 1]);
  c[1] = 0.5 * (v[n] + v[n + g.stride_j()]);
  c[2] = 0.5 * (w[n] + w[n + g.stride_k()]);
}

// Cross-section fields on the ny × nz cells, index j + ny·k.
struct CrossSection {
  std::vector<double> U, V, W;     // means [m/s]
  std::vector<double> uu, vv, ww;  // variances ⟨u'²⟩ … [m²/s²]
  std::vector<double> uv, uw, vw;  // covariances [m²/s²]
};

class DuctStatistics {
 public:
  // probes: (y/h, z/h) of the two-point correlations, h the duct side.
  DuctStatistics(const Grid& g, double nu, std::vector<std::array<double, 2>> probes);
  void sample(const Velocity& vel, const Threads& threads);
  long long samples() const { return samples_; }

  CrossSection raw() const;               // x- and time-averaged
  CrossSection quadrant_averaged() const;  // … and folded over the four quadrants
  // R_ww(Δx) for each probe, Δx = 0 … nx/2 cells.
  std::vector<std::vector<double>> two_point() const;
  const std::vector<std::array<double, 2>>& probes() const { return probes_; }
  double mean_wall_shear() const { return samples_ ? wall_sum_ / double(samples_) : 0.0; }
  double mean_bulk_velocity() const { return samples_ ? bulk_sum_ / double(samples_) : 0.0; }

  void save(CheckpointWriter& out) const;
  void load(CheckpointReader& in);

 private:
  friend class GpuDns;  // gpu/gpu_dns.hpp accumulates these sums on the device
  Grid g_;
  double nu_;
  std::vector<std::array<double, 2>> probes_;
  std::vector<std::array<int, 2>> probe_cells_;
  long long samples_ = 0;
  double wall_sum_ = 0, bulk_sum_ = 0;
  // Sums over x and samples of the cell-centred u, v, w and their products.
  std::vector<double> su_, sv_, sw_, suu_, svv_, sww_, suv_, suw_, svw_;
  std::vector<double> corr_;  // per probe: Σ w(x) w(x + Δx), Δx = 0 … nx/2
  std::vector<double> probe_sum_;  // per probe: Σ w
};

// Linear interpolation in z of a cross-section field at z/h = z_over_h for every cell row j.
std::vector<double> profile_at(const Grid& g, const std::vector<double>& f, double z_over_h);

}  // namespace pfdem::ch3
