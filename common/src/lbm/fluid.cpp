#include "pfdem/lbm/fluid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include "pfdem/core/errors.hpp"
#include "pfdem/lbm/d2q9.hpp"
#include "pfdem/lbm/d3q15.hpp"
#include "pfdem/lbm/d3q19.hpp"
#include "pfdem/lbm/mach.hpp"
#include "pfdem/lbm/moments.hpp"

namespace pfdem::lbm {

namespace {

// --- packs of nodes ------------------------------------------------------------------------
// The step works on packs of W consecutive nodes of a row held in one SIMD vector (the GCC/Clang
// vector extension; plain double for W = 1). W is the machine's widest vector (Fluid::sweep):
// rows whose length n0 it divides go in aligned packs (rows start at multiples of n0 in the
// 64-byte-aligned lattices), longer rows in unaligned packs, shorter ones in packs of 2 or 1.
#if defined(__AVX512F__)
constexpr int kWidestPack = 8;
#elif defined(__AVX__)
constexpr int kWidestPack = 4;
#else
constexpr int kWidestPack = 2;
#endif

template <int W>
struct PackOf;
template <>
struct PackOf<1> {
  using type = double;
};
template <>
struct PackOf<2> {
  typedef double type __attribute__((vector_size(16)));
};
template <>
struct PackOf<4> {
  typedef double type __attribute__((vector_size(32)));
};
template <>
struct PackOf<8> {
  typedef double type __attribute__((vector_size(64)));
};
template <int W>
using Pack = typename PackOf<W>::type;

template <int W>
inline Pack<W> load(const double* p) {
  Pack<W> v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <int W>
inline double lane(const Pack<W>& v, int k) {
  if constexpr (W == 1)
    return v;
  else
    return v[k];
}

// Stores a pack at p (aligned to the pack's size if non_temporal). non_temporal: with a
// non-temporal store, which skips the read-for-ownership (write-allocate) of the line: the lattice
// being written is not read again in this step, and write-allocate would be a third of a step's
// traffic. The caller issues store_fence() before other threads may read what it wrote.
template <int W>
inline void store(double* p, const Pack<W>& v, bool non_temporal) {
#if defined(__AVX512F__)
  if constexpr (W == 8)
    if (non_temporal) return _mm512_stream_pd(p, reinterpret_cast<const __m512d&>(v));
#endif
#if defined(__AVX__)
  if constexpr (W == 4)
    if (non_temporal) return _mm256_stream_pd(p, reinterpret_cast<const __m256d&>(v));
#endif
#if defined(__SSE2__)
  if constexpr (W == 2)
    if (non_temporal) return _mm_stream_pd(p, reinterpret_cast<const __m128d&>(v));
#endif
  std::memcpy(p, &v, sizeof v);
}

// Lanes [from, to) of v only, to p + from …: the pack's other targets belong to another link.
template <int W>
inline void store_lanes(double* p, const Pack<W>& v, int from, int to) {
  for (int k = from; k < to; ++k) p[k] = lane<W>(v, k);
}

// Lanes [k, k + W) of the 2W lanes of (lo, hi): the packs of a row shifted by k nodes.
template <int k, int W>
inline Pack<W> window(const Pack<W>& lo, const Pack<W>& hi) {
  if constexpr (W == 1) {
    return k == 0 ? lo : hi;
  } else {
    return [&]<int... j>(std::integer_sequence<int, j...>) {
      return __builtin_shufflevector(lo, hi, (k + j)...);
    }(std::make_integer_sequence<int, W>{});
  }
}

// How far ahead the step prefetches the populations it will load (nodes: 1 KiB per direction).
constexpr int kPrefetchAhead = 128;

inline void store_fence() {
#if defined(__SSE2__)
  _mm_sfence();
#endif
}

// Halfway bounce-back (boundaries.hpp): f*_i of a node next to a wall moving at u_w comes back
// to the node as f_ī − 2 w_i ρ (e_i·u_w)/c_s²; cu = e_i·u_w. T: double or a pack.
template <class L, class T>
inline T reflected(int i, const T& f, const T& density, double cu) {
  return f - 2.0 * L::w[i] * density * cu / L::cs2;
}

// The collision (Eq. 4.2 with Eq. 4.9) of a pack of nodes, in place.
template <class L, bool forced, bool field>
struct Collision {
  Bgk bgk;
  GuoForcing guo;
  std::array<double, L::dim> body_force;
  const double* force_field;  // F[d·cells + cell] when field
  std::size_t cells;

  // p[i]: the deviations f̄_i = f_i − w_i of W nodes from `cell` on, replaced by f̄*_i; returns
  // their densities. δρ = Σ f̄ and Σ f̄ e are the sums of f (Σ w = 1, Σ w e = 0); u carries the
  // half-force shift when forced (Eq. 4.12).
  template <int W>
  Pack<W> collide(std::array<Pack<W>, L::q>& p, std::size_t cell) const {
    using P = Pack<W>;
    const Moments<L, P> sum = partial_moments<L, 0, L::q, P>([&](int i) { return p[i]; });
    const P drho = sum.density, rho = 1.0 + drho;
    std::array<P, L::dim> u, force;
    P uf{};
    if constexpr (!forced) {
      const P inverse = 1.0 / rho;  // one division per node, not one per component
      for (int d = 0; d < L::dim; ++d) u[d] = sum.momentum[d] * inverse;
    } else {
      for (int d = 0; d < L::dim; ++d) {
        force[d] = P{} + body_force[d];
        if constexpr (field) force[d] += load<W>(force_field + d * cells + cell);
      }
      u = GuoForcing::velocity<L::dim>(rho, sum.momentum, force);
      uf = dot(u, force);
    }
    const P uu = squared(u);
    [&]<int... i>(std::integer_sequence<int, i...>) {
      (relax_pair<i>(p, drho, uu, u, force, uf), ...);
    }(std::make_integer_sequence<int, L::q>{});
    return rho;
  }

  // The pair i, ī = L::opposite[i] (once, for i ≤ ī): BGK (Eq. 4.2) and Guo's source (Eq. 4.9).
  template <int i, class P>
  void relax_pair(std::array<P, L::q>& p, const P& drho, const P& uu,
                  const std::array<P, L::dim>& u, const std::array<P, L::dim>& force,
                  const P& uf) const {
    constexpr int o = L::opposite[i];
    if constexpr (o >= i) {
      bgk.relax_pair<L>(i, p[i], p[o], drho, uu, u);
      if constexpr (forced) {
        p[i] += guo.source<L>(i, u, force, uf);
        if constexpr (o != i) p[o] += guo.source<L>(o, u, force, uf);
      }
    }
  }
};

// Loads the q populations of the pack of nodes [x, x + W) of a row (f: node 0 of the row in A,
// direction 0; `cell` its index) into p and collides them; returns their densities.
template <int W, class C, std::size_t q>
inline Pack<W> load_and_collide(const C& collision, const double* f, std::size_t cells,
                                std::size_t cell, int x, std::array<Pack<W>, q>& p) {
#pragma GCC unroll 32
  for (std::size_t i = 0; i < q; ++i) p[i] = load<W>(f + i * cells + x);
  return collision.template collide<W>(p, cell + x);
}

// What direction i of a collided row does in B: shifted to its target row, reflected back into
// the row (its links cross a wall along y or z), or dropped (they cross an open face). Along x
// only the end node's link can cross a face: it wraps (periodic), bounces back, or neither (an
// open face: fill_open_faces supplies the populations entering there). Places are offsets from
// the row's node 0 in B, direction 0.
struct RowLink {
  enum Kind { shift, reflect, drop } kind;
  std::ptrdiff_t dst;  // shift: node 0 of the target row, direction i; reflect: of this row, ī
  double cu;           // reflect: e_i·u_wall
  enum End { wrap, wall, none } end;  // e_ix ≠ 0, shift or drop: the end node's link along x
  std::ptrdiff_t end_dst;             // wall: the end node, direction ī
  double end_cu;                      // wall: e_i·u_wall of that x face
};
template <class L>
struct RowPlan {
  std::array<RowLink, L::q> links;
  bool shifts_only;  // every link a shift (a row off the y and z faces)
};

// The links of the row whose node 0 has coordinates x (x[0] = 0). A wall wins over the other
// faces (the highest axis's wall velocity), then an open face (boundaries.hpp). Rows with the same
// position relative to the y and z faces (first, inner, last: RowPlans) have the same plan.
template <class L>
RowPlan<L> plan_row(const Grid<L::dim>& grid, const Boundaries<L::dim>& boundaries,
                    const std::array<int, L::dim>& x) {
  const int n0 = grid.n[0];
  const std::ptrdiff_t cells = grid.cells(), base = grid.index(x);
  RowPlan<L> plan{{}, true};
  for (int i = 0; i < L::q; ++i) {
    RowLink& link = plan.links[i];
    // The faces that the row's links in direction i cross along y (and z): the same for every
    // node of the row.
    std::array<int, L::dim> to = x;
    const Face<L::dim>* wall = nullptr;
    bool open = false;
    for (int a = 1; a < L::dim; ++a) {
      to[a] += L::c[i][a];
      const int side = to[a] < 0 ? 0 : (to[a] >= grid.n[a] ? 1 : -1);
      if (side < 0) continue;
      const Face<L::dim>& face = boundaries.face(a, side);
      switch (face.type) {
        case BoundaryType::periodic: to[a] += side == 0 ? grid.n[a] : -grid.n[a]; break;
        case BoundaryType::wall: wall = &face; break;
        case BoundaryType::open: open = true; break;
      }
    }
    if (wall) {  // the whole row reflects into itself
      link = {RowLink::reflect, L::opposite[i] * cells, dot_e<L>(i, wall->wall_velocity_lu),
              RowLink::none, 0, 0.0};
      plan.shifts_only = false;
      continue;
    }
    link = {open ? RowLink::drop : RowLink::shift,
            i * cells + static_cast<std::ptrdiff_t>(grid.index(to)) - base, 0.0, RowLink::none, 0,
            0.0};
    plan.shifts_only = plan.shifts_only && !open;
    if (const int cx = L::c[i][0]; cx != 0) {
      const Face<L::dim>& face = boundaries.face(0, cx > 0 ? 1 : 0);
      if (face.type == BoundaryType::periodic) {
        link.end = RowLink::wrap;
      } else if (face.type == BoundaryType::wall) {
        link.end = RowLink::wall;
        link.end_dst = L::opposite[i] * cells + (cx > 0 ? n0 - 1 : 0);
        link.end_cu = dot_e<L>(i, face.wall_velocity_lu);
      }
    }
  }
  return plan;
}

// The plans of the 3^(dim−1) kinds of rows (first, inner or last along y and along z), and which
// kind a row is.
template <class L>
class RowPlans {
 public:
  RowPlans(const Grid<L::dim>& grid, const Boundaries<L::dim>& boundaries) : grid_(grid) {
    for (int k = 0; k < kKinds; ++k) {
      std::array<int, L::dim> x{};
      for (int a = 1, kind = k; a < L::dim; ++a, kind /= 3)
        x[a] = kind % 3 == 0 ? 0 : (kind % 3 == 1 ? 1 : grid.n[a] - 1);
      plans_[k] = plan_row<L>(grid, boundaries, x);
    }
  }
  const RowPlan<L>& of_row(std::size_t row) const {
    int kind = 0;
    for (int a = 1, weight = 1; a < L::dim; ++a, weight *= 3) {
      const int y = static_cast<int>(row % grid_.n[a]);
      row /= grid_.n[a];
      kind += weight * (y == 0 ? 0 : (y == grid_.n[a] - 1 ? 2 : 1));
    }
    return plans_[kind];
  }

 private:
  static constexpr int kKinds = L::dim == 2 ? 3 : 9;
  Grid<L::dim> grid_;
  std::array<RowPlan<L>, kKinds> plans_;
};

// Direction i of the pack of nodes [x, x + W) of a row (x > 0): its collided populations v,
// those of the pack before, prev, and the densities rho. shifts_only: every link of the row is
// a shift (a row off the y and z faces, most rows), known at compile time.
template <class L, int W, int i, bool shifts_only>
inline void stream_pack(double* b, const RowLink& link, const Pack<W>& v, const Pack<W>& prev,
                        const Pack<W>& rho, int x, bool non_temporal) {
  constexpr int cx = L::c[i][0];
  if (!shifts_only && link.kind != RowLink::shift) {
    if (link.kind == RowLink::reflect)
      store<W>(b + link.dst + x, reflected<L>(i, v, rho, link.cu), non_temporal);
    return;
  }
  if constexpr (cx == 0)
    store<W>(b + link.dst + x, v, non_temporal);
  else if constexpr (cx > 0)  // target nodes [x, x + W) take nodes x − 1 … x + W − 2
    store<W>(b + link.dst + x, window<W - 1, W>(prev, v), non_temporal);
  else  // target nodes [x − W, x) take nodes x − W + 1 … x
    store<W>(b + link.dst + x - W, window<1, W>(prev, v), non_temporal);
}

// What the pack loop leaves of direction i: the row's first pack (it has no pack before it) and
// the links of the end nodes across the x faces, node 0 (lane 0 of the first pack) and node
// n0 − 1 (lane W − 1 of the last).
template <class L, int W, int i>
inline void stream_row_ends(double* b, const RowLink& link, const Pack<W>& first,
                            const Pack<W>& last, const Pack<W>& first_rho,
                            const Pack<W>& last_rho, int n0, bool non_temporal) {
  constexpr int cx = L::c[i][0];
  if (link.kind == RowLink::reflect) {
    store<W>(b + link.dst, reflected<L>(i, first, first_rho, link.cu), non_temporal);
    return;
  }
  if constexpr (cx == 0) {
    if (link.kind == RowLink::shift) store<W>(b + link.dst, first, non_temporal);
    return;
  }
  if (link.kind == RowLink::shift) {
    if constexpr (cx > 0) {  // target nodes [0, W) take nodes n0 − 1, 0, …, W − 2
      const Pack<W> out = window<W - 1, W>(last, first);
      if (link.end == RowLink::wrap)
        store<W>(b + link.dst, out, non_temporal);
      else
        store_lanes<W>(b + link.dst, out, 1, W);
    } else {  // target nodes [n0 − W, n0) take nodes n0 − W + 1, …, n0 − 1, 0
      const Pack<W> out = window<1, W>(last, first);
      if (link.end == RowLink::wrap)
        store<W>(b + link.dst + n0 - W, out, non_temporal);
      else
        store_lanes<W>(b + link.dst + n0 - W, out, 0, W - 1);
    }
  }
  if (link.end == RowLink::wall) {
    const double f_end = cx > 0 ? lane<W>(last, W - 1) : lane<W>(first, 0);
    const double rho_end = cx > 0 ? lane<W>(last_rho, W - 1) : lane<W>(first_rho, 0);
    b[link.end_dst] = reflected<L>(i, f_end, rho_end, link.end_cu);
  }
}

// Collides one row of n0 nodes (f and b point at node 0 of the row, direction 0, in A and B;
// `cell` is its index) pack by pack, and stores each pack's populations straight to their places
// in B as the links say (plan_row): the pack of direction i shifted by e_ix nodes is assembled
// from two neighbouring packs in registers (window), so every store is one whole aligned pack
// and each population is written once. The row's first pack is stored last, with the end nodes.
template <class L, int W, bool shifts_only, class C>
[[gnu::flatten]] void collide_and_stream_row(const C& collision, const double* f, double* b,
                                             std::size_t cells, std::size_t cell, int n0,
                                             const std::array<RowLink, L::q>& links,
                                             bool non_temporal) {
  using P = Pack<W>;
  constexpr int q = L::q;
  const C local = collision;  // a copy: the stores to B cannot alias it (kept in registers)
  std::array<P, q> first, previous, p;
  const P first_rho = load_and_collide<W>(local, f, cells, cell, 0, first);
  previous = first;
  P rho = first_rho;
  for (int x = W; x < n0; x += W) {
    // The populations kPrefetchAhead nodes on (in this row or the next), into L1 only (NTA):
    // the hardware prefetcher alone left a core short of bandwidth with 9 to 19 streams
    // (D3Q15 96³ +20-40 %, D2Q9 1024² +10-25 %, docs/benchmarks.md).
    if (cell + x + kPrefetchAhead < cells)
#pragma GCC unroll 32
      for (int i = 0; i < q; ++i) __builtin_prefetch(f + i * cells + x + kPrefetchAhead, 0, 0);
    rho = load_and_collide<W>(local, f, cells, cell, x, p);
    [&]<int... i>(std::integer_sequence<int, i...>) {
      (stream_pack<L, W, i, shifts_only>(b, links[i], p[i], previous[i], rho, x, non_temporal),
       ...);
    }(std::make_integer_sequence<int, q>{});
    previous = p;
  }
  [&]<int... i>(std::integer_sequence<int, i...>) {
    (stream_row_ends<L, W, i>(b, links[i], first[i], previous[i], first_rho, rho, n0,
                              non_temporal),
     ...);
  }(std::make_integer_sequence<int, q>{});
}

// Direction i of a pack of nodes [x, x + W) of a row whose packs are not aligned (its length n0
// not a multiple of W): stored unaligned at x + e_ix, the end nodes' lanes one by one.
template <class L, int W, int i, bool shifts_only>
inline void stream_unaligned_pack(double* b, const RowLink& link, const Pack<W>& v,
                                  const Pack<W>& rho, int x, int n0) {
  constexpr int cx = L::c[i][0];
  if (!shifts_only && link.kind == RowLink::reflect) {
    store<W>(b + link.dst + x, reflected<L>(i, v, rho, link.cu), false);
    return;
  }
  const bool shift = shifts_only || link.kind == RowLink::shift;
  if constexpr (cx == 0) {
    if (shift) store<W>(b + link.dst + x, v, false);
  } else if constexpr (cx > 0) {  // node n0 − 1 is lane W − 1 of the last pack
    const bool last = x + W == n0;
    if (shift && !last) store<W>(b + link.dst + x + 1, v, false);
    if (shift && last) {
      store_lanes<W>(b + link.dst + x + 1, v, 0, W - 1);
      if (link.end == RowLink::wrap) b[link.dst] = lane<W>(v, W - 1);
    }
    if (last && link.end == RowLink::wall)
      b[link.end_dst] = reflected<L>(i, lane<W>(v, W - 1), lane<W>(rho, W - 1), link.end_cu);
  } else {  // node 0 is lane 0 of the first pack
    if (shift && x > 0) store<W>(b + link.dst + x - 1, v, false);
    if (shift && x == 0) {
      store_lanes<W>(b + link.dst - 1, v, 1, W);
      if (link.end == RowLink::wrap) b[link.dst + n0 - 1] = lane<W>(v, 0);
    }
    if (x == 0 && link.end == RowLink::wall)
      b[link.end_dst] = reflected<L>(i, lane<W>(v, 0), lane<W>(rho, 0), link.end_cu);
  }
}

// collide_and_stream_row for a row of n0 ≥ W nodes, n0 not a multiple of W: packs at x = 0, W,
// 2W, … and a last one at n0 − W that overlaps the one before (its nodes are collided twice, to
// the same values, and stored twice), with ordinary unaligned stores.
template <class L, int W, bool shifts_only, class C>
[[gnu::flatten]] void collide_and_stream_unaligned_row(const C& collision, const double* f,
                                                       double* b, std::size_t cells,
                                                       std::size_t cell, int n0,
                                                       const std::array<RowLink, L::q>& links) {
  using P = Pack<W>;
  const C local = collision;
  std::array<P, L::q> p;
  for (int x = 0;; x = std::min(x + W, n0 - W)) {
    const P rho = load_and_collide<W>(local, f, cells, cell, x, p);
    [&]<int... i>(std::integer_sequence<int, i...>) {
      (stream_unaligned_pack<L, W, i, shifts_only>(b, links[i], p[i], rho, x, n0), ...);
    }(std::make_integer_sequence<int, L::q>{});
    if (x == n0 - W) break;
  }
}

}  // namespace

template <class L>
Fluid<L>::Fluid(const Grid<dim>& grid, double tau, const Boundaries<dim>& boundaries, int threads)
    : grid_(grid),
      boundaries_(boundaries),
      bgk_(tau),
      guo_(tau),
      cells_(grid.cells()),
      f_(q * cells_),
      f_next_(q * cells_),
      pool_(std::make_unique<ThreadPool>(threads)) {
  boundaries_.validate();
  initialise(1.0, Vec<dim>::Zero());
}

template <class L>
void Fluid<L>::initialise(double rho, const Vec<dim>& u_lu) {
  check_lattice_mach(u_lu.norm(), "initial velocity");
  for (std::size_t c = 0; c < cells_; ++c) set_equilibrium(c, rho, u_lu);
}

template <class L>
void Fluid<L>::set_equilibrium(std::size_t cell, double rho, const Vec<dim>& u_lu) {
  std::array<double, dim> u;
  for (int d = 0; d < dim; ++d) u[d] = u_lu[d];
  for (int i = 0; i < q; ++i) f_[i * cells_ + cell] = equilibrium_deviation<L>(i, rho - 1.0, u);
}

template <class L>
void Fluid<L>::set_populations(const std::vector<double>& f) {
  if (f.size() != f_.size())
    throw InputError("populations", std::to_string(f.size()) + " values",
                     std::to_string(f_.size()) + " (q x cells of this lattice)");
  f_.assign(f.begin(), f.end());
}

template <class L>
void Fluid<L>::set_body_force(const Vec<dim>& force_lu) {
  for (int d = 0; d < dim; ++d) body_force_[d] = force_lu[d];
}

template <class L>
void Fluid<L>::clear_force_field() {
  force_field_.assign(dim * cells_, 0.0);
}

template <class L>
void Fluid<L>::add_force(std::size_t cell, const Vec<dim>& force_lu) {
  if (force_field_.empty()) clear_force_field();
  for (int d = 0; d < dim; ++d) force_field_[d * cells_ + cell] += force_lu[d];
}

template <class L>
auto Fluid<L>::force(std::size_t cell) const -> Vec<dim> {
  Vec<dim> force;
  for (int d = 0; d < dim; ++d)
    force[d] = body_force_[d] + (force_field_.empty() ? 0.0 : force_field_[d * cells_ + cell]);
  return force;
}

template <class L>
double Fluid<L>::density(std::size_t cell) const {
  double drho = 0.0;
  for (int i = 0; i < q; ++i) drho += f_[i * cells_ + cell];
  return 1.0 + drho;
}

template <class L>
auto Fluid<L>::velocity(std::size_t cell) const -> Vec<dim> {
  Vec<dim> j = force(cell) * 0.5;  // half-force shift (after Eq. 4.12)
  for (int i = 0; i < q; ++i)
    for (int d = 0; d < dim; ++d) j[d] += L::c[i][d] * f_[i * cells_ + cell];
  return j / density(cell);
}

template <class L>
double Fluid<L>::total_mass() const {
  double excess = 0.0;  // Σ (ρ − 1) = Σ f̄, summed before the order-1 part is added
  for (double f : f_) excess += f;
  return static_cast<double>(cells_) + excess;
}

template <class L>
auto Fluid<L>::total_momentum() const -> Vec<dim> {
  Vec<dim> p = Vec<dim>::Zero();
  for (int i = 0; i < q; ++i) {
    double s = 0.0;
    for (std::size_t c = 0; c < cells_; ++c) s += f_[i * cells_ + c];
    for (int d = 0; d < dim; ++d) p[d] += L::c[i][d] * s;
  }
  return p;
}

template <class L>
double Fluid<L>::max_speed() const {
  return velocity(fastest_cell()).norm();
}

template <class L>
std::size_t Fluid<L>::fastest_cell() const {
  std::size_t fastest = 0;
  double max = -1.0;
  for (std::size_t c = 0; c < cells_; ++c)
    if (const double speed = velocity(c).norm(); speed > max) {
      max = speed;
      fastest = c;
    }
  return fastest;
}

template <class L>
void Fluid<L>::check_mach() const {
  check_lattice_mach(max_speed(), "lattice Mach number");
}

template <class L>
void Fluid<L>::step() {
  const bool uniform =
      std::any_of(body_force_.begin(), body_force_.end(), [](double v) { return v != 0.0; });
  if (!force_field_.empty())
    sweep<Forcing::field>();
  else if (uniform)
    sweep<Forcing::uniform>();
  else
    sweep<Forcing::none>();
  fill_open_faces();
  f_.swap(f_next_);
  ++steps_;
}

template <class L>
template <typename Fluid<L>::Forcing mode>
void Fluid<L>::sweep() {
  // Packs of the widest width if it divides the rows (every pack aligned), or, for other row
  // lengths, of the same width unaligned, or of the widest width that divides a short row.
  const int n0 = grid_.n[0];
  if (n0 % kWidestPack == 0) return sweep_packs<mode, kWidestPack, true>();
  if (n0 >= kWidestPack) return sweep_packs<mode, kWidestPack, false>();
  if (n0 % 2 == 0) return sweep_packs<mode, 2, true>();
  sweep_packs<mode, 1, true>();
}

template <class L>
template <typename Fluid<L>::Forcing mode, int W, bool aligned>
void Fluid<L>::sweep_packs() {
  const Collision<L, mode != Forcing::none, mode == Forcing::field> collision{
      bgk_, guo_, body_force_, force_field_.data(), cells_};
  const int n0 = grid_.n[0];
  // Non-temporal stores only for lattices well beyond the caches; a small lattice that stays in
  // cache between steps is faster with ordinary stores.
  // PFDEM_LBM_STREAMING_STORES=0 or 1 overrides the choice (benchmarks/lbm_bench.cpp compares).
  static const char* forced = std::getenv("PFDEM_LBM_STREAMING_STORES");
  const bool non_temporal = forced && (forced[0] == '0' || forced[0] == '1')
                                ? forced[0] == '1'
                                : 2 * f_.size() * sizeof(double) > (std::size_t{32} << 20);
  const RowPlans<L> plans(grid_, boundaries_);
  pool_->parallel_for(cells_ / n0, [&](std::size_t row_begin, std::size_t row_end, int) {
    for (std::size_t row = row_begin; row < row_end; ++row) {
      const std::size_t base = row * n0;
      const RowPlan<L>& plan = plans.of_row(row);
      const double* a = f_.data() + base;
      double* b = f_next_.data() + base;
      using C = decltype(collision);
      if constexpr (aligned)
        (plan.shifts_only ? collide_and_stream_row<L, W, true, C>
                          : collide_and_stream_row<L, W, false, C>)(collision, a, b, cells_, base,
                                                                    n0, plan.links, non_temporal);
      else
        (plan.shifts_only ? collide_and_stream_unaligned_row<L, W, true, C>
                          : collide_and_stream_unaligned_row<L, W, false, C>)(
            collision, a, b, cells_, base, n0, plan.links);
    }
    store_fence();
  });
}

template <class L>
void Fluid<L>::fill_open_faces() {
  for (int a = 0; a < dim; ++a) {
    const std::size_t stride = grid_.stride(a);
    const std::size_t layers = cells_ / (stride * grid_.n[a]);  // cells above axis a
    for (int side = 0; side < 2; ++side) {
      if (boundaries_.face(a, side).type != BoundaryType::open) continue;
      const std::size_t layer = side == 0 ? 0 : grid_.n[a] - 1;
      const std::ptrdiff_t inward = side == 0 ? stride : -static_cast<std::ptrdiff_t>(stride);
      for (std::size_t hi = 0; hi < layers; ++hi)
        for (std::size_t lo = 0; lo < stride; ++lo) {
          const std::size_t cell = lo + stride * (layer + grid_.n[a] * hi);
          for (int i = 0; i < q; ++i) {
            const bool entering = side == 0 ? L::c[i][a] > 0 : L::c[i][a] < 0;
            if (entering) f_next_[i * cells_ + cell] = f_next_[i * cells_ + cell + inward];
          }
        }
    }
  }
}

template class Fluid<D2Q9>;
template class Fluid<D3Q15>;
template class Fluid<D3Q19>;

}  // namespace pfdem::lbm
