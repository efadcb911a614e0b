// The lattice-Boltzmann fluid: populations, BGK + Guo forcing (Eq. 4.2-4.9 / 5.2-5.8), face
// boundaries and one fused collide-and-stream step.
//
// Layout and step, chosen for memory bandwidth: structure of arrays f[α][cell] (each direction a
// contiguous array, x fastest, 64-byte aligned), two lattices A and B. A step takes the lattice a
// row (an x-run of nodes) at a time and the row a pack of W nodes at a time (W = 8 with AVX-512,
// the widest SIMD vector that divides the row): it loads a pack's q populations from A (prefetched
// 128 nodes ahead), collides them in registers, and stores each direction straight to its place in
// B, the packs shifted along x assembled from two neighbouring packs in registers so that every
// store is a whole aligned vector; where links cross a face (decided once per kind of row, not per
// node) they are reflected or dropped instead. Then it swaps A and B: q·8 bytes read and q·8
// written per node, each population loaded and stored once, the minimum for a two-lattice scheme.
// For lattices beyond the caches (A + B > 32 MiB) the stores are non-temporal, which skips the
// read-for-ownership of each written line (otherwise a third of the traffic);
// PFDEM_LBM_STREAMING_STORES=0/1 overrides.
// Stored populations are post-streaming (pre-collision), so moments and IBM interpolation read
// them directly. They are stored as deviations f̄_α = f_α − w_α from the fluid at rest with ρ = 1
// (Skordos 1993; Palabos does the same), so round-off is relative to the deviations: mass drifts
// ~1e-16 in 1e4 steps instead of ~1e-12 (tests/common/lbm/mass_conservation_test.cpp). Rows of
// nodes are shared among the threads of a ThreadPool; each population has one writer, so results
// do not depend on the thread count.
//
// Everything here is in lattice units (Δx = Δt = 1, density ~ 1); convert with
// pfdem::units::LatticeScale. Supported lattices: D2Q9, D3Q15, D3Q19 (instantiated in fluid.cpp).
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <new>
#include <vector>

#include "pfdem/core/vec.hpp"
#include "pfdem/lbm/bgk.hpp"
#include "pfdem/lbm/boundaries.hpp"
#include "pfdem/lbm/grid.hpp"
#include "pfdem/lbm/guo_forcing.hpp"
#include "pfdem/core/parallel.hpp"

namespace pfdem::lbm {

// Storage on 64-byte boundaries (a cache line, an AVX-512 vector): with rows of a multiple of 8
// nodes every row of every direction starts a line, so the step's non-temporal stores write whole
// lines (std::vector's memory from malloc starts 16 bytes into one: D3Q15 1.2-1.5x slower).
template <class T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t alignment{64};
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), alignment)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, alignment); }
  friend bool operator==(const CacheLineAllocator&, const CacheLineAllocator&) { return true; }
};
using Populations = std::vector<double, CacheLineAllocator<double>>;

template <class L>
class Fluid {
 public:
  static constexpr int dim = L::dim;
  static constexpr int q = L::q;
  using Lattice = L;

  // Refuses τ ≤ 1/2 (InputError "tau"), inconsistent faces (Boundaries::validate), threads < 1.
  Fluid(const Grid<dim>& grid, double tau, const Boundaries<dim>& boundaries, int threads = 1);

  const Grid<dim>& grid() const { return grid_; }
  const Boundaries<dim>& boundaries() const { return boundaries_; }
  double tau() const { return bgk_.tau; }
  double viscosity_lu() const { return bgk_.viscosity_lu(); }
  long steps_done() const { return steps_; }

  // --- state --------------------------------------------------------------------------------
  // Every node at equilibrium f^eq(ρ, u) (Eq. 4.3); checks the lattice Mach number of u.
  void initialise(double rho, const Vec<dim>& u_lu);
  // One node at equilibrium; call check_mach() after setting a whole field.
  void set_equilibrium(std::size_t cell, double rho, const Vec<dim>& u_lu);
  double population(int i, std::size_t cell) const { return L::w[i] + f_[i * cells_ + cell]; }
  // The stored deviations f̄[α·cells + cell]: for checkpoints (restore with set_populations).
  const Populations& populations() const { return f_; }
  void set_populations(const std::vector<double>& f);

  // --- forcing (F in Eq. 4.9, force per node in lattice units) -------------------------------
  // Uniform body force on every node (gravity, a driving pressure gradient).
  void set_body_force(const Vec<dim>& force_lu);
  // The per-node force field, e.g. spread by the IBM (Eq. 4.10 / 5.9). clear_force_field()
  // zeroes it (it is allocated on first use); add_force() accumulates into it. Both persist
  // until cleared: clear once per step before spreading.
  void clear_force_field();
  void add_force(std::size_t cell, const Vec<dim>& force_lu);
  // The force field itself, F[d·cells + cell] (allocated, zeroed, on first use): for spreading
  // loops that add many point forces at once (same effect as add_force).
  double* force_field_data() {
    if (force_field_.empty()) clear_force_field();
    return force_field_.data();
  }
  std::size_t cells() const { return cells_; }
  // The fluid's threads, for a caller's own parallel loops between steps (one set of threads for
  // LBM, IBM and DEM: idle threads of separate pools spin and slow the busy ones on few cores).
  ThreadPool& pool() { return *pool_; }
  // Body force + field at a node: the F used by the next step() and by velocity().
  Vec<dim> force(std::size_t cell) const;

  // --- moments ------------------------------------------------------------------------------
  double density(std::size_t cell) const;  // Eq. 4.5
  // Eq. 4.4 with the half-force shift: u = (Σ f e + F/2)/ρ, F = force(cell).
  Vec<dim> velocity(std::size_t cell) const;
  double total_mass() const;          // Σ ρ over all nodes
  Vec<dim> total_momentum() const;    // Σ Σ f e over all nodes (without the half force)
  double max_speed() const;           // max |u| (lattice units)
  std::size_t fastest_cell() const;   // the node of max |u| (the first, if several)
  void check_mach() const;            // check_lattice_mach(max_speed(), "lattice Mach number")

  // --- evolution ----------------------------------------------------------------------------
  // One time step: collide (BGK + Guo) every node, stream with the face conditions, swap.
  void step();

 private:
  enum class Forcing { none, uniform, field };
  template <Forcing mode>
  void sweep();
  template <Forcing mode, int W, bool aligned>
  void sweep_packs();  // sweep() with packs of W nodes (aligned: W divides the rows)
  void fill_open_faces();

  Grid<dim> grid_;
  Boundaries<dim> boundaries_;
  Bgk bgk_;
  GuoForcing guo_;
  std::size_t cells_;
  Populations f_, f_next_;           // lattices A and B, f̄[α·cells + cell] = f − w
  std::array<double, dim> body_force_{};
  std::vector<double> force_field_;  // F[d·cells + cell]; empty until first used
  std::unique_ptr<ThreadPool> pool_;
  long steps_ = 0;
};

}  // namespace pfdem::lbm
