#include "coupled_solver.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pfdem/core/errors.hpp"
#include "pfdem/core/log.hpp"
#include "pfdem/dem/contact_model.hpp"
#include "pfdem/ibm/immersed_boundary.hpp"
#include "pfdem/lbm/force_units.hpp"
#include "pfdem/lbm/grid.hpp"

namespace pfdem::ch4 {

namespace {
using lbm::BoundaryType;
using lbm::Grid;

// Which faces of the box are no-slip walls: they become DEM planes too.
struct WallFace {
  int axis, side;
};
std::vector<WallFace> wall_faces(const lbm::Boundaries<2>& b) {
  std::vector<WallFace> faces;
  for (int axis = 0; axis < 2; ++axis)
    for (int side = 0; side < 2; ++side)
      if (b.face(axis, side).type == BoundaryType::wall) faces.push_back({axis, side});
  return faces;
}
}  // namespace

CoupledSolver::CoupledSolver(const CoupledCase& c, int threads)
    : case_(c),
      scale_{c.dx_m, c.dt_s, c.fluid_density_kg_m3},
      repulsion_{c.lj_epsilon_j, c.lj_threshold_m} {
  fluid_ = std::make_unique<Fluid>(Grid<2>({c.nx, c.ny}), c.tau, c.boundaries, threads);
  // The DEM of a few hundred discs takes ~30 µs a step on one thread, less than the barriers of a
  // threaded step cost on a shared 2-core machine; it is threaded only for large counts.
  if (c.discs.size() >= 4096) dem_pool_ = &fluid_->pool();
  if (c.discs.size() >= 16) ibm_pool_ = &fluid_->pool();
  const Vec2 box(c.nx * c.dx_m, c.ny * c.dx_m);

  // DEM: the discs with density λρ (λ = 1 unless density enlargement), the wall faces as planes.
  auto& s = dem_;
  s.materials = c.materials;
  s.model = dem::make_contact_model(c.contact);
  s.particles.depth = c.disc_depth_m;
  double r_min = std::numeric_limits<double>::infinity(), r_max = 0;
  for (const DiscSpec& d : c.discs) {
    const double r = 0.5 * d.diameter_m;
    s.particles.add(d.position_m, r, c.density_factor * d.density_kg_m3, d.material, d.material);
    const double depth = c.disc_depth_m > 0 ? c.disc_depth_m : d.diameter_m;
    depth_.push_back(depth);
    mass_.push_back(d.density_kg_m3 * std::numbers::pi * r * r * depth);
    inertia_.push_back(0.5 * mass_.back() * r * r);
    fluid_mass_.push_back(c.fluid_density_kg_m3 * std::numbers::pi * r * r * depth);
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
  }
  for (const WallFace& f : wall_faces(c.boundaries)) {
    Vec2 point = Vec2::Zero(), normal = Vec2::Zero();
    point[f.axis] = f.side == 0 ? 0.0 : box[f.axis];
    normal[f.axis] = f.side == 0 ? 1.0 : -1.0;
    s.walls.push_back(dem::make_plane<2>(lbm::face_name(2, f.axis, f.side), point, normal, 0));
  }
  s.settings.domain_lo = Vec2::Zero();
  s.settings.domain_hi = box;
  s.settings.gravity = c.gravity_m_s2;
  s.settings.tolerance_m = 0.25 * r_min;
  s.settings.rebuild_distance_m = 0.5 * s.settings.tolerance_m;
  s.settings.max_overlap_fraction = c.max_overlap_fraction;
  // Eq. 4.16 on the (possibly enlarged) density; N sub-steps fill one LBM step exactly.
  const double dt_max = c.safety * s.rayleigh_time_step();
  substeps_ = int(std::max(1.0, std::ceil(c.dt_s / dt_max - 1e-9)));
  s.settings.time_step_s = c.dt_s / substeps_;
  s.initialize(*dem_pool_);

  // IBM: one body per disc, points every ~Δs_l on its circumference.
  const size_t n = c.discs.size();
  bodies_.resize(n);
  for (size_t i = 0; i < n; ++i)
    ibm::add_circle(points_, int(i), 0.5 * c.discs[i].diameter_m / c.dx_m, c.marker_spacing_lu);
  ibm_force_lu_.assign(n, Vec2::Zero());
  ibm_torque_lu_.assign(n, 0.0);
  fluid_force_.assign(n, Vec2::Zero());
  fluid_torque_.assign(n, 0.0);
  inside_p_.assign(n, Vec2::Zero());
  inside_l_.assign(n, 0.0);
  log::info("LBM {} x {} nodes, dx = {} m, tau = {}, dt = {} s; {} discs, {} IBM points "
            "(spacing {} h); DEM dt = {} s = dt_LBM / {} (Rayleigh {} s at density x {})",
            c.nx, c.ny, c.dx_m, c.tau, c.dt_s, n, points_.size(), c.marker_spacing_lu,
            s.settings.time_step_s, substeps_, s.rayleigh_time_step(), c.density_factor);
}

void CoupledSolver::step() {
  place_markers();
  exchange_momentum();
  stream_and_collide();
  advance_particles();
  ++steps_;
}

void CoupledSolver::place_markers() {
  ScopedTimer t(timers_, "ibm");
  const auto& P = dem_.particles;
  for (size_t i = 0; i < P.size(); ++i) {
    bodies_[i].centre_lu = Vec2(Grid<2>::to_lattice(P.position[i].x(), case_.dx_m),
                                Grid<2>::to_lattice(P.position[i].y(), case_.dx_m));
    bodies_[i].velocity_lu = P.velocity[i] * (case_.dt_s / case_.dx_m);
    bodies_[i].omega_lu = P.angular_velocity[i] * case_.dt_s;
  }
  points_.update(bodies_);
}

void CoupledSolver::exchange_momentum() {
  ScopedTimer t(timers_, "ibm");
  // ibm::apply_momentum_exchange, arranged for speed: the read-only half (Lagrange interpolation
  // and momentum exchange, Eq. 4.6-4.8, and the cosine-delta weights, Eq. 4.11-4.12) is shared
  // among threads by points; the spreading (Eq. 4.10) is
  // shared by rows of nodes, each thread adding every point's contribution to its own rows in
  // point order, so each node sums in the same order as the serial loop and the result does not
  // depend on the thread count. The body loads (Eq. 4.14-4.15) are summed serially in point order.
  fluid_->clear_force_field();
  if (moments_step_ != fluid_->steps_done()) compute_moments();
  const size_t n = points_.size();
  g_lu_.resize(n);
  spread_.resize(n);
  const size_t cells = fluid_->cells();
  const auto& grid = fluid_->grid();
  const double* rho = moments_.data();
  const double* jx = rho + cells;
  const double* jy = jx + cells;
  ibm_pool_->parallel_for(n, [&](size_t begin, size_t end, int) {
    for (size_t l = begin; l < end; ++l) {
      const Vec2& x = points_.position[l];
      // Eq. 4.6 applied to ρ = Σ f and Σ f e instead of each f_α (the interpolation is linear),
      // and Eq. 4.7-4.8 summed: g = Σ_β e_β (f_β' − f_β) = 2 (ρ U_BC − Σ_α e_α f_α), since
      // Σ_α w_α e_α e_α = c_s² I (ibm::momentum_exchange_force_density, to round-off).
      const auto axes = ibm::lagrange_stencils(*fluid_, x);
      double r = 0, px = 0, py = 0;
      for (int ky = 0; ky < axes[1].size; ++ky)
        for (int kx = 0; kx < axes[0].size; ++kx) {
          const double w = axes[0].weight[kx] * axes[1].weight[ky];
          const size_t cell = size_t(axes[0].node[kx]) + size_t(grid.n[0]) * size_t(axes[1].node[ky]);
          r += w * rho[cell];
          px += w * jx[cell];
          py += w * jy[cell];
        }
      const Vec2& u = points_.velocity[l];
      g_lu_[l] = Vec2(2.0 * (r * u.x() - px), 2.0 * (r * u.y() - py));
      double kept = 1.0;  // the rest of the force goes to the walls (absorb)
      const auto delta = ibm::spreading_stencils(*fluid_, x, case_.wall_spreading, kept);
      PointSpread& s = spread_[l];
      s.force = g_lu_[l] * points_.weight[l];
      s.size_x = delta[0].size;
      s.size_y = delta[1].size;
      for (int k = 0; k < 4; ++k) {
        s.node_x[k] = delta[0].node[k];
        s.weight_x[k] = delta[0].weight[k];
        s.node_y[k] = delta[1].node[k];
        s.weight_y[k] = delta[1].weight[k];
      }
    }
  });
  double* force = fluid_->force_field_data();
  const int rows = grid.n[1], nx = grid.n[0];
  ibm_pool_->parallel_for(size_t(rows), [&](size_t row_begin, size_t row_end, int) {
    const int y0 = int(row_begin), y1 = int(row_end);
    for (size_t l = 0; l < n; ++l) {
      const PointSpread& s = spread_[l];
      for (int ky = 0; ky < s.size_y; ++ky) {
        const int y = s.node_y[ky];
        if (y < y0 || y >= y1) continue;
        for (int kx = 0; kx < s.size_x; ++kx) {
          double w = 1.0;  // as ibm::for_each_node: x weight first, then y
          w *= s.weight_x[kx];
          w *= s.weight_y[ky];
          const size_t cell = size_t(s.node_x[kx]) + size_t(nx) * size_t(y);
          force[cell] += s.force.x() * w;
          force[cells + cell] += s.force.y() * w;
        }
      }
    }
  });
  std::fill(ibm_force_lu_.begin(), ibm_force_lu_.end(), Vec2::Zero());
  std::fill(ibm_torque_lu_.begin(), ibm_torque_lu_.end(), 0.0);
  for (size_t l = 0; l < n; ++l) {
    const Vec2& spread = spread_[l].force;
    ibm_force_lu_[size_t(points_.body[l])] -= spread;
    ibm_torque_lu_[size_t(points_.body[l])] += cross(points_.offset[l], Vec2(-spread));
  }
}

void CoupledSolver::stream_and_collide() {
  {
    ScopedTimer t(timers_, "lbm");
    fluid_->step();
  }
  ScopedTimer t(timers_, "ibm");
  const size_t n = bodies_.size();
  std::vector<Vec2> p(n, Vec2::Zero());
  std::vector<double> l(n, 0.0);
  if (case_.internal_fluid == InternalFluid::lattice) inside_momentum(p, l);
  for (size_t i = 0; i < n; ++i) {
    // dP_in/dt over one step, lattice units (Δt = 1); zero when the term is off.
    const Vec2 dp = p[i] - inside_p_[i];
    const double dl = l[i] - inside_l_[i];
    fluid_force_[i] = lbm::force_to_si<2>(scale_, Vec2(ibm_force_lu_[i] + dp), depth_[i]);
    fluid_torque_[i] = lbm::torque_to_si<2>(scale_, ibm_torque_lu_[i] + dl, depth_[i]);
  }
  inside_p_ = std::move(p);
  inside_l_ = std::move(l);
}

void CoupledSolver::compute_moments() {
  using L = lbm::D2Q9;
  const size_t cells = fluid_->cells();
  moments_.resize(3 * cells);
  const double* f = fluid_->populations().data();
  double* out = moments_.data();
  const auto& grid = fluid_->grid();
  const int nx = grid.n[0], ny = grid.n[1];
  // Only the nodes the IBM reads: per row, the span of the discs' boxes (R + 3 around the centre
  // covers the Lagrange stencils of points that move up to a spacing before the next step).
  row_lo_.assign(size_t(ny), nx);
  row_hi_.assign(size_t(ny), -1);
  for (size_t i = 0; i < bodies_.size(); ++i) {
    const Vec2 c = bodies_[i].centre_lu;
    const double reach = 0.5 * case_.discs[i].diameter_m / case_.dx_m + 3.0;
    const int x0 = std::max(0, int(std::floor(c.x() - reach))), x1 = std::min(nx - 1, int(std::ceil(c.x() + reach)));
    const int y0 = std::max(0, int(std::floor(c.y() - reach))), y1 = std::min(ny - 1, int(std::ceil(c.y() + reach)));
    for (int y = y0; y <= y1; ++y) {
      row_lo_[size_t(y)] = std::min(row_lo_[size_t(y)], x0);
      row_hi_[size_t(y)] = std::max(row_hi_[size_t(y)], x1);
    }
  }
  fluid_->pool().parallel_for(size_t(ny), [&](size_t row_begin, size_t row_end, int) {
    for (size_t y = row_begin; y < row_end; ++y) {
      const size_t first = y * size_t(nx);
      for (size_t cell = first + size_t(std::max(0, row_lo_[y])); int(cell - first) <= row_hi_[y]; ++cell) {
        double d = 0, px = 0, py = 0;
#pragma GCC unroll 9
        for (int q = 0; q < L::q; ++q) {
          const double v = f[q * cells + cell];  // stored as f − w: Σ w = 1, Σ w e = 0
          d += v;
          px += L::c[q][0] * v;
          py += L::c[q][1] * v;
        }
        out[cell] = 1.0 + d;
        out[cells + cell] = px;
        out[2 * cells + cell] = py;
      }
    }
  });
  moments_step_ = fluid_->steps_done();
}

void CoupledSolver::inside_momentum(std::vector<Vec2>& momentum, std::vector<double>& angular) {
  const auto& grid = fluid_->grid();
  if (moments_step_ != fluid_->steps_done()) compute_moments();
  const double* force = fluid_->force_field_data();
  const size_t cells = fluid_->cells();
  const double* jx = moments_.data() + cells;
  const double* jy = jx + cells;
  // Each disc's sums are its own (one writer each), so threads do not change the result. ρu at a
  // node is Σ f e + F/2 (Eq. 4.4 with the half-force shift).
  ibm_pool_->parallel_for(bodies_.size(), [&](size_t begin, size_t end, int) {
  for (size_t i = begin; i < end; ++i) {
    const Vec2 c = bodies_[i].centre_lu;
    const double r = 0.5 * case_.discs[i].diameter_m / case_.dx_m;
    const double reach = r + 0.5;  // α > 0 only closer than R + 1/2 to the centre
    const int y0 = std::max(0, int(std::ceil(c.y() - reach))), y1 = std::min(grid.n[1] - 1, int(std::floor(c.y() + reach)));
    Vec2 p = Vec2::Zero();
    double l = 0;
    for (int y = y0; y <= y1; ++y) {
      const double dy = y - c.y(), half = std::sqrt(std::max(0.0, reach * reach - dy * dy));
      const int x0 = std::max(0, int(std::ceil(c.x() - half))), x1 = std::min(grid.n[0] - 1, int(std::floor(c.x() + half)));
      for (int x = x0; x <= x1; ++x) {
        const double rx = x - c.x();
        const double alpha = std::clamp(r - std::sqrt(rx * rx + dy * dy) + 0.5, 0.0, 1.0);
        const size_t cell = size_t(x) + size_t(grid.n[0]) * size_t(y);
        const double ax = alpha * (jx[cell] + 0.5 * force[cell]);
        const double ay = alpha * (jy[cell] + 0.5 * force[cells + cell]);
        p.x() += ax;
        p.y() += ay;
        l += rx * ay - dy * ax;
      }
    }
    momentum[i] = p;
    angular[i] = l;
  }
  });
}

void CoupledSolver::add_repulsion(std::vector<Vec2>& force) const {
  if (case_.repulsion != Repulsion::lennard_jones) return;
  const auto& P = dem_.particles;
  for (size_t i = 0; i < P.size(); ++i) {
    for (size_t j = i + 1; j < P.size(); ++j) {
      const Vec2 d = P.position[i] - P.position[j];
      const double f = repulsion_.force(d.norm(), P.radius[i] + P.radius[j]);
      if (f == 0.0) continue;
      force[i] += f * d.normalized();
      force[j] -= f * d.normalized();
    }
    for (const auto& w : dem_.walls) {
      const double s = (P.position[i] - w.origin).dot(w.normal);  // centre-to-wall distance
      force[i] += repulsion_.force(2 * s, 2 * P.radius[i]) * w.normal;
    }
  }
}

void CoupledSolver::advance_particles() {
  ScopedTimer t(timers_, "dem");
  auto& P = dem_.particles;
  const double lambda = case_.density_factor;
  std::vector<Vec2> extra(P.size(), Vec2::Zero());
  add_repulsion(extra);
  for (size_t i = 0; i < P.size(); ++i)
    P.external_force[i] = lambda * (fluid_force_[i] + extra[i] - fluid_mass_[i] * case_.gravity_m_s2);
  const double dt = dem_.settings.time_step_s;
  for (int k = 0; k < substeps_; ++k) {
    dem_.advance(1, *dem_pool_);
    for (size_t i = 0; i < P.size(); ++i) P.angular_velocity[i] += dt * fluid_torque_[i] / inertia_[i];
    max_overlap_ = std::max(max_overlap_, dem_.counters().max_overlap_ratio);
  }
}

void CoupledSolver::save(CheckpointWriter& out) const {
  out.put(steps_);
  out.put(max_overlap_);
  out.put_vector(fluid_->populations());
  out.put_vector(fluid_force_);
  out.put_vector(fluid_torque_);
  out.put_vector(inside_p_);
  out.put_vector(inside_l_);
  dem_.save(out);
}

void CoupledSolver::load(CheckpointReader& in) {
  steps_ = in.get<long long>();
  max_overlap_ = in.get<double>();
  fluid_->set_populations(in.get_vector<double>());
  moments_step_ = -1;
  fluid_force_ = in.get_vector<Vec2>();
  fluid_torque_ = in.get_vector<double>();
  inside_p_ = in.get_vector<Vec2>();
  inside_l_ = in.get_vector<double>();
  dem_.load(in);
  if (fluid_force_.size() != bodies_.size())
    throw InputError("--restart", in.file().string(),
                     format("a checkpoint with {} discs (it has {})", bodies_.size(), fluid_force_.size()));
  dem_.initialize(*dem_pool_);
}

}  // namespace pfdem::ch4
