#include "pibm_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "pfdem/core/errors.hpp"
#include "pfdem/core/log.hpp"
#include "pfdem/dem/contact_model.hpp"
#include "pfdem/ibm/immersed_boundary.hpp"
#include "pfdem/lbm/d2q9.hpp"
#include "pfdem/lbm/d3q15.hpp"
#include "pfdem/lbm/force_units.hpp"
#include "pfdem/lbm/grid.hpp"

namespace pfdem::ch5 {

namespace {

template <int Dim>
Vec<Dim> head(const Vec3& x) {
  return x.head<Dim>();
}

// Volume of a body in the DEM's geometry: a sphere in 3D, a disc as thick as its diameter in 2D
// (DESIGN §5.1, dem/particles.hpp).
template <int Dim>
double volume(double r) {
  return Dim == 3 ? 4.0 / 3.0 * std::numbers::pi * r * r * r : std::numbers::pi * r * r * 2 * r;
}

}  // namespace

template <class L>
PibmSolver<L>::PibmSolver(const PibmCase& c, int threads)
    : case_(c),
      scale_{c.dx_m, c.dt_s, c.fluid_density_kg_m3},
      dem_pool_(c.bodies.size() >= 256 ? threads : 1),
      pibm_pool_(c.bodies.size() >= 64 ? threads : 1) {
  std::array<int, dim> n;
  lbm::Boundaries<dim> faces;
  for (int a = 0; a < dim; ++a) {
    n[size_t(a)] = c.n[size_t(a)];
    for (int side = 0; side < 2; ++side) faces.set(a, side, c.faces[size_t(2 * a + side)]);
  }
  fluid_ = std::make_unique<Fluid>(lbm::Grid<dim>(n), c.tau, faces, threads);
  const V box = head<dim>(c.box_m());
  // The unit in which the momentum balance is reported: N in 3D, N per metre of depth in 2D.
  force_unit_n_ = lbm::force_unit_n<dim>(scale_, 1.0);

  auto& s = dem_;
  s.materials = c.materials;
  s.model = dem::make_contact_model(c.contact);
  const size_t nb = c.bodies.size();
  double r_min = std::numeric_limits<double>::infinity(), r_small_max = 0, r_max = 0;
  drag_rate_ = 0;
  for (size_t i = 0; i < nb; ++i) {
    const BodySpec& b = c.bodies[i];
    const double r = 0.5 * b.diameter_m;
    s.particles.add(head<dim>(b.position_m), r, c.density_factor * b.density_kg_m3, b.material,
                    int32_t(b.kind));
    mass_.push_back(b.density_kg_m3 * volume<dim>(r));
    fluid_mass_.push_back(c.fluid_density_kg_m3 * volume<dim>(r));
    home_.push_back(head<dim>(b.position_m));
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
    if (b.kind != BodyKind::ibm_fixed) {
      r_small_max = std::max(r_small_max, r);
      pibm_.push_back(i);
      ibm::LagrangianPoints<dim> one;  // A_p (3D) or d (2D) from common/ibm
      ibm::add_particle<dim>(one, int(i), b.diameter_m / c.dx_m);
      weight_lu_.push_back(one.weight[0]);
    } else {
      weight_lu_.push_back(0.0);
    }
    if (b.kind == BodyKind::pibm) {
      // C0/m: the drag of Eq. 5.12 at ρ = 1 per unit mass, C0 = 2 A_p (lattice) in SI.
      const double depth = dim == 2 ? 2 * r : 1.0;
      const double c0 = lbm::force_unit_n<dim>(scale_, depth) * 2.0 * weight_lu_.back() * c.dt_s / c.dx_m;
      const double rate = c0 / mass_.back();
      if (drag_rate_ == 0) drag_rate_ = rate;
      if (std::abs(rate - drag_rate_) > 1e-12 * drag_rate_)
        throw InputError(format("particle {}", i),
                         format("diameter {} m, density {} kg/m^3", b.diameter_m, b.density_kg_m3),
                         "the diameter and density of the other moving particles (the PIBM drag is "
                         "integrated by the DEM's global damping, one rate for all)");
    }
  }
  for (int a = 0; a < dim; ++a)
    for (int side = 0; side < 2; ++side) {
      if (c.faces[size_t(2 * a + side)] != lbm::BoundaryType::wall) continue;
      V point = V::Zero(), normal = V::Zero();
      point[a] = side == 0 ? 0.0 : box[a];
      normal[a] = side == 0 ? 1.0 : -1.0;
      s.walls.push_back(dem::make_plane<dim>(lbm::face_name(dim, a, side), point, normal, 0));
    }
  s.settings.domain_lo = V::Zero();
  s.settings.domain_hi = box;
  s.settings.gravity = head<dim>(c.gravity_m_s2);
  s.settings.tolerance_m = 0.25 * r_min;
  s.settings.rebuild_distance_m = 0.5 * s.settings.tolerance_m;
  // Boxes sized by the small particles: a large IBM sphere maps into many boxes (linked_cells.hpp).
  s.settings.box_size_m = r_max > r_small_max ? 2 * (r_small_max + s.settings.tolerance_m) : 0.0;
  s.settings.max_overlap_fraction = c.max_overlap_fraction;
  s.settings.damping_rate_1_s = drag_rate_;
  const double dt_max = c.safety * s.rayleigh_time_step();
  substeps_ = int(std::max(1.0, std::ceil(c.dt_s / dt_max - 1e-9)));
  s.settings.time_step_s = c.dt_s / substeps_;
  s.initialize(dem_pool_);

  for (size_t i = 0; i < nb; ++i) {
    if (c.bodies[i].kind != BodyKind::ibm_fixed) continue;
    ibm_body_index_.push_back(i);
    ibm::RigidBody<dim> body;
    body.centre_lu = lattice_position(i);
    ibm_bodies_.push_back(body);
    const double r_lu = 0.5 * c.bodies[i].diameter_m / c.dx_m;
    if constexpr (dim == 3)
      ibm::add_sphere(ibm_points_, int(ibm_bodies_.size() - 1), r_lu, c.ibm_spacing_lu);
    else
      ibm::add_circle(ibm_points_, int(ibm_bodies_.size() - 1), r_lu, c.ibm_spacing_lu);
  }
  ibm_points_.update(ibm_bodies_);
  rest_force_n_.assign(nb, V::Zero());
  start_lu_.assign(nb, V::Zero());
  fluid_force_.assign(nb, V::Zero());
  log::info("{}: {} LBM {} nodes, dx = {} m, tau = {}, dt = {} s; {} PIBM particles ({} moving), "
            "{} IBM spheres ({} surface points, spacing {} h); DEM dt = {} s = dt_LBM / {} "
            "(Rayleigh {} s at density x {}); PIBM drag relaxation time {} s = {} dt_LBM",
            c.name, L::name, fluid_->grid().cells(), c.dx_m, c.tau, c.dt_s, pibm_.size(),
            c.moving_count(), ibm_bodies_.size(), ibm_points_.size(), c.ibm_spacing_lu,
            s.settings.time_step_s, substeps_, s.rayleigh_time_step(), c.density_factor,
            drag_rate_ > 0 ? 1.0 / drag_rate_ : 0.0, drag_rate_ > 0 ? 1.0 / (drag_rate_ * c.dt_s) : 0.0);
}

template <class L>
auto PibmSolver<L>::lattice_position(size_t i) const -> V {
  V x;
  for (int a = 0; a < dim; ++a) x[a] = lbm::Grid<dim>::to_lattice(dem_.particles.position[i][a], case_.dx_m);
  return x;
}

template <class L>
void PibmSolver<L>::step() {
  interpolate();
  advance_particles();
  spread();
  stream_and_collide();
  ++steps_;
}

template <class L>
void PibmSolver<L>::interpolate() {
  ScopedTimer t(timers_, "pibm");
  const auto& P = dem_.particles;
  const double to_lu = case_.dt_s / case_.dx_m;
  pibm_pool_.parallel_for(pibm_.size(), [&](size_t begin, size_t end, int) {
    for (size_t k = begin; k < end; ++k) {
      const size_t i = pibm_[k];
      start_lu_[i] = lattice_position(i);
      const auto f = ibm::interpolate_populations(*fluid_, start_lu_[i]);  // Eq. 5.4-5.5
      double rho = 0;
      for (double v : f) rho += v;
      const V g0 = ibm::momentum_exchange_force_density<L>(f, V::Zero());  // Eq. 5.6-5.7, U = 0
      const double w = weight_lu_[i];
      V force_lu = -w * g0;  // Eq. 5.12 at rest
      if (case_.bodies[i].kind == BodyKind::pibm) force_lu -= 2.0 * (rho - 1.0) * w * (P.velocity[i] * to_lu);
      const double depth = dim == 2 ? 2 * P.radius[i] : 1.0;
      rest_force_n_[i] = force_lu * lbm::force_unit_n<dim>(scale_, depth);
    }
  });
}

template <class L>
void PibmSolver<L>::advance_particles() {
  ScopedTimer t(timers_, "dem");
  auto& P = dem_.particles;
  const size_t nb = P.size();
  const double lambda = case_.density_factor;
  const V g = head<dim>(case_.gravity_m_s2);
  for (size_t i = 0; i < nb; ++i) {
    if (case_.bodies[i].kind == BodyKind::pibm)
      P.external_force[i] = lambda * (rest_force_n_[i] - fluid_mass_[i] * g);
    else
      P.external_force[i] = -P.mass[i] * g;  // held in place
  }
  const double dt = dem_.settings.time_step_s;
  const double c = 0.5 * drag_rate_ * dt;  // the damping's Crank-Nicolson factor (integrator.hpp)
  std::vector<V> impulse(nb, V::Zero());
  std::vector<V> v_old(nb);
  std::vector<Angular<dim>> w_old(nb);
  for (int k = 0; k < substeps_; ++k) {
    v_old = P.velocity;
    w_old = P.angular_velocity;
    dem_.advance(1, dem_pool_);
    for (size_t i = 0; i < nb; ++i) {
      if (case_.bodies[i].kind == BodyKind::pibm) {
        // The damping force −β (v_old + v_new)/2 is the velocity part of Eq. 5.12.
        impulse[i] += rest_force_n_[i] - drag_rate_ * mass_[i] * 0.5 * (v_old[i] + P.velocity[i]);
        P.angular_velocity[i] = (1 + c) * P.angular_velocity[i] + c * w_old[i];
      } else {
        P.position[i] = home_[i];
        P.velocity[i] = V::Zero();
        P.angular_velocity[i] = zero_angular<dim>();
      }
    }
    max_overlap_ = std::max(max_overlap_, dem_.counters().max_overlap_ratio);
  }
  for (size_t i = 0; i < nb; ++i)
    fluid_force_[i] = case_.bodies[i].kind == BodyKind::pibm ? V(impulse[i] / substeps_) : rest_force_n_[i];
}

template <class L>
void PibmSolver<L>::spread() {
  const auto& P = dem_.particles;
  {
    ScopedTimer t(timers_, "pibm");
    fluid_->clear_force_field();
    // Eq. 5.9-5.11 at the positions the populations were interpolated at (the DEM has moved the
    // particles since), so interpolation and spreading use the same stencil.
    to_walls_ = V::Zero();
    for (size_t i : pibm_) {
      const double depth = dim == 2 ? 2 * P.radius[i] : 1.0;
      const V spread_lu = -fluid_force_[i] / lbm::force_unit_n<dim>(scale_, depth);
      double kept = 1.0;
      ibm::for_each_node(fluid_->grid(), ibm::spreading_stencils(*fluid_, start_lu_[i], case_.wall_spreading, kept),
                         [&](std::size_t cell, double d) { fluid_->add_force(cell, spread_lu * d); });
      to_walls_ += (1.0 - kept) * spread_lu;
    }
  }
  if (!ibm_bodies_.empty()) {
    ScopedTimer t(timers_, "ibm");
    const auto loads = ibm::apply_momentum_exchange(*fluid_, ibm_points_, int(ibm_bodies_.size()));
    for (size_t b = 0; b < loads.size(); ++b)
      fluid_force_[ibm_body_index_[b]] = loads[b].force_lu * force_unit_n_;
  }
  ScopedTimer t(timers_, "pibm");
  // Momentum balance in the reporting unit (N, or N per metre of depth in 2D).
  V on_fluid = V::Zero(), on_bodies = V::Zero();
  const size_t cells = fluid_->grid().cells();
  for (size_t cell = 0; cell < cells; ++cell) on_fluid += fluid_->force(cell);
  for (size_t i = 0; i < P.size(); ++i) {
    const double depth = dim == 2 && kind(i) != BodyKind::ibm_fixed ? 2 * P.radius[i] : 1.0;
    on_bodies += fluid_force_[i] / depth;
  }
  force_on_fluid_ = (on_fluid + to_walls_) * force_unit_n_;
  force_on_bodies_ = on_bodies;
}

template <class L>
void PibmSolver<L>::stream_and_collide() {
  ScopedTimer t(timers_, "lbm");
  fluid_->step();
}

template <class L>
void PibmSolver<L>::save(CheckpointWriter& out) const {
  out.put(steps_);
  out.put(max_overlap_);
  out.put(force_on_fluid_);
  out.put(force_on_bodies_);
  out.put_vector(fluid_->populations());
  out.put_vector(fluid_force_);
  dem_.save(out);
}

template <class L>
void PibmSolver<L>::load(CheckpointReader& in) {
  steps_ = in.get<long long>();
  max_overlap_ = in.get<double>();
  force_on_fluid_ = in.get<V>();
  force_on_bodies_ = in.get<V>();
  fluid_->set_populations(in.get_vector<double>());
  fluid_force_ = in.get_vector<V>();
  dem_.load(in);
  if (fluid_force_.size() != case_.bodies.size() || dem_.particles.size() != case_.bodies.size())
    throw InputError("--restart", in.file().string(),
                     format("a checkpoint with {} bodies (it has {})", case_.bodies.size(), fluid_force_.size()));
  dem_.initialize(dem_pool_);
}

template class PibmSolver<lbm::D2Q9>;
template class PibmSolver<lbm::D3Q15>;

}  // namespace pfdem::ch5
