// GCC's tuning for AMD Zen 1 (AVX2 in two 128-bit halves) vectorises with 2 lanes; the
// collision's long dependency chains (sums of q populations, division, relaxation) run 1.2-1.3x
// faster with 4 lanes per iteration there (lbm_bench, docs/benchmarks.md). Where 256 bits is the
// widest vector, prefer it; leave the compiler's choice on AVX-512 machines.
#if defined(__GNUC__) && !defined(__clang__) && defined(__AVX2__) && !defined(__AVX512F__)
#pragma GCC target("prefer-vector-width=256")
#endif

#include "pfdem/lbm/fluid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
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

// Copies n doubles to dst (8-byte aligned, any offset); if non_temporal, with non-temporal stores where the
// destination is vector-aligned: the lattice being written is not read again in this step, so
// the stores bypass the cache and skip the read-for-ownership (write-allocate) of each line, a
// third of the traffic of an ordinary two-lattice step. Ordinary stores for the unaligned head and
// tail. The caller issues store_fence() before other threads may read dst.
inline void stream_copy(double* __restrict dst, const double* __restrict src, std::size_t n,
                        bool non_temporal) {
  if (!non_temporal) {
    for (std::size_t k = 0; k < n; ++k) dst[k] = src[k];
    return;
  }
#if defined(__AVX512F__)
  constexpr std::uintptr_t align = 64;
#elif defined(__AVX__)
  constexpr std::uintptr_t align = 32;
#elif defined(__SSE2__)
  constexpr std::uintptr_t align = 16;
#else
  constexpr std::uintptr_t align = 1;
#endif
  std::size_t k = 0;
  if constexpr (align > 1) {
    while (k < n && (reinterpret_cast<std::uintptr_t>(dst + k) & (align - 1)) != 0) {
      dst[k] = src[k];
      ++k;
    }
    constexpr std::size_t width = align / sizeof(double);
    for (; k + width <= n; k += width) {
#if defined(__AVX512F__)
      _mm512_stream_pd(dst + k, _mm512_loadu_pd(src + k));
#elif defined(__AVX__)
      _mm256_stream_pd(dst + k, _mm256_loadu_pd(src + k));
#elif defined(__SSE2__)
      _mm_stream_pd(dst + k, _mm_loadu_pd(src + k));
#endif
    }
  }
  for (; k < n; ++k) dst[k] = src[k];
}

inline void store_fence() {
#if defined(__SSE2__)
  _mm_sfence();
#endif
}

// Rows are collided and streamed in pieces of this many nodes (Fluid::sweep), a multiple of 8
// so that a piece of a 64-byte aligned row is whole cache lines.
constexpr int kChunk = 64;

#if defined(__AVX512F__)
constexpr int kVectorRegisters = 32;
#else
constexpr int kVectorRegisters = 16;
#endif

// Halfway bounce-back (boundaries.hpp): f*_i of a node next to a wall moving at u_w comes back
// to the node as f_ī − 2 w_i ρ (e_i·u_w)/c_s²; cu = e_i·u_w.
template <class L>
inline double reflected(int i, double f, double density, double cu) {
  return f - 2.0 * L::w[i] * density * cu / L::cs2;
}

// The moments of a piece's nodes (pass 1 of a two-pass collision), one array per quantity over x.
template <int Dim>
struct RowMoments {
  std::vector<double> drho, rho, uu, uf;  // ρ − 1, ρ, u·u, u·F
  std::array<std::vector<double>, Dim> u, force;  // force only for a force field
  explicit RowMoments(int n) : drho(n), rho(n), uu(n), uf(n) {
    for (auto& v : u) v.resize(n);
    for (auto& v : force) v.resize(n);
  }
};

// The collision (Eq. 4.2 with Eq. 4.9) of a piece of a row, vectorised across its nodes: in one
// pass, or in two (the moments of every node, then the relaxation of one pair of opposite
// directions at a time) where one node's q populations, moments and temporaries would not fit
// in the vector registers (collide). Each pass works on a local copy of the members, so that
// the compiler keeps them in registers: read through `this`, a store to the buffers could alias
// them, and GCC reloaded ω and redid ω·w_i for every 4 nodes (7 of a pair loop's 29 instructions).
template <class L, bool forced, bool field>
struct Collision {
  Bgk bgk;
  GuoForcing guo;
  std::array<double, L::dim> body_force;
  const double* force_field;  // F[d·cells + cell] when field
  std::size_t cells;

  // Pass 1 of two: f points at the deviations f̄ = f − w of n nodes (f[i·cells + x]), base is
  // the first node's cell.
  void moments(const double* __restrict f, std::size_t base, int n, RowMoments<L::dim>& m) const {
    const std::size_t stride = cells;
    const Collision local = *this;
    // D3Q15/D3Q19 in two loops, over the rest and axis directions (the first 1 + 2·dim) and then
    // the others, with the partial sums kept in m.drho and m.u: one loop over all q loaded them
    // at once and spilled them to the stack (D3Q15 24³ 8 % slower). D2Q9's nine fit.
    constexpr int split = L::q > 9 ? 1 + 2 * L::dim : 0;
    if constexpr (split > 0) {
#pragma GCC ivdep
      for (int x = 0; x < n; ++x) {
        const Moments<L> part =
            partial_moments<L, 0, split>([&](int i) { return f[i * stride + x]; });
        m.drho[x] = part.density;
        for (int d = 0; d < L::dim; ++d) m.u[d][x] = part.momentum[d];
      }
    }
#pragma GCC ivdep
    for (int x = 0; x < n; ++x) {
      Moments<L> sum = partial_moments<L, split, L::q>([&](int i) { return f[i * stride + x]; });
      if constexpr (split > 0) {
        sum.density += m.drho[x];
        for (int d = 0; d < L::dim; ++d) sum.momentum[d] += m.u[d][x];
      }
      const NodeMoments node = local.node_moments(sum, base + x);
      m.drho[x] = node.drho;
      m.rho[x] = node.rho;
      m.uu[x] = node.uu;
      m.uf[x] = node.uf;
      for (int d = 0; d < L::dim; ++d) m.u[d][x] = node.u[d];
      if constexpr (field)
        for (int d = 0; d < L::dim; ++d) m.force[d][x] = node.force[d];
    }
  }

  // What the collision needs of one node: δρ, ρ, u (with the half-force shift when forced,
  // Eq. 4.12), u·u, u·F and F, from the sums δρ = Σ f̄ and Σ f̄ e of its deviations (Σ w = 1 and
  // Σ w e = 0, so they are the sums of f).
  struct NodeMoments {
    double drho, rho, uu, uf;
    std::array<double, L::dim> u, force;
  };
  NodeMoments node_moments(const Moments<L>& sum, std::size_t cell) const {
    NodeMoments m;
    m.drho = sum.density;
    m.rho = 1.0 + m.drho;
    m.force = body_force;
    m.uf = 0.0;
    if constexpr (!forced) {
      const double inverse = 1.0 / m.rho;  // one division per node, not one per component
      for (int d = 0; d < L::dim; ++d) m.u[d] = sum.momentum[d] * inverse;
    } else {
      if constexpr (field)
        for (int d = 0; d < L::dim; ++d) m.force[d] += force_field[d * cells + cell];
      m.u = GuoForcing::velocity<L::dim>(m.rho, sum.momentum, m.force);
      m.uf = dot(m.u, m.force);
    }
    m.uu = squared(m.u);
    return m;
  }

  // The collision of the pair i, ī = L::opposite[i] of one node, a = f_i and b = f_ī in place:
  // BGK (Eq. 4.2) plus, when forced, Guo's source (Eq. 4.9). Both passes call it.
  template <int i>
  void relax_pair_of_node(double& a, double& b, double drho, double uu,
                          const std::array<double, L::dim>& u,
                          const std::array<double, L::dim>& force, double uf) const {
    constexpr int o = L::opposite[i];
    bgk.relax_pair<L>(i, a, b, drho, uu, u);
    if constexpr (forced) {
      a += guo.source<L>(i, u, force, uf);
      if constexpr (o != i) b += guo.source<L>(o, u, force, uf);
    }
  }

  // The relaxation of the pair i, ī of one node's populations p (in place).
  template <int i>
  void relax_node_pair(std::array<double, L::q>& p, const NodeMoments& m) const {
    if constexpr (L::opposite[i] >= i)
      relax_pair_of_node<i>(p[i], p[L::opposite[i]], m.drho, m.uu, m.u, m.force, m.uf);
  }

  // The collision of n nodes in one pass, each node's q populations and moments in registers
  // (collide says where they fit): post[k·run + x] = f*_k of node x, rho[x] its density.
  // flatten: everything it calls is inlined, or GCC calls the forcing's source per node and
  // direction and the loop is not vectorised (5x slower with a force field).
  [[gnu::flatten]] void collide_row(const double* __restrict f, std::size_t base, int n,
                                    double* __restrict post, std::size_t run,
                                    double* __restrict rho) const {
    const std::size_t stride = cells;
    const Collision local = *this;
#pragma GCC ivdep
    for (int x = 0; x < n; ++x) {
      std::array<double, L::q> p;
#pragma GCC unroll 32
      for (int i = 0; i < L::q; ++i) p[i] = f[i * stride + x];
      constexpr int split = L::q > 9 ? 1 + 2 * L::dim : 0;  // pass 1's order of the sums
      Moments<L> sum = partial_moments<L, split, L::q>([&](int i) { return p[i]; });
      if constexpr (split > 0) {
        const Moments<L> part = partial_moments<L, 0, split>([&](int i) { return p[i]; });
        sum.density += part.density;
        for (int d = 0; d < L::dim; ++d) sum.momentum[d] += part.momentum[d];
      }
      const NodeMoments m = local.node_moments(sum, base + x);
      [&]<int... i>(std::integer_sequence<int, i...>) {
        (local.template relax_node_pair<i>(p, m), ...);
      }(std::make_integer_sequence<int, L::q>{});
#pragma GCC unroll 32
      for (int i = 0; i < L::q; ++i) post[i * run + x] = p[i];
      rho[x] = m.rho;
    }
  }

  // The collision of nodes [a, b) of the row whose first node is `base` (f points at its
  // populations): post[k·run + x] = f*_k of node x, rho[x] its density. One pass where a
  // node's populations and temporaries fit in the vector registers, two passes (moments, then
  // the pairs) where they do not: D3Q15/D3Q19 with 16 registers (AVX2) spilled them to the
  // stack in one pass (17 % slower), D2Q9 with 16 and every lattice with 32 (AVX-512) run
  // faster in one (docs/benchmarks.md).
  void collide(const double* f, std::size_t base, int a, int b, double* post, std::size_t run,
               double* rho, RowMoments<L::dim>& m) const {
    if constexpr (L::q <= 9 || kVectorRegisters >= 32) {
      collide_row(f + a, base + a, b - a, post + a, run, rho + a);
    } else {
      moments(f + a, base + a, b - a, m);
      [&]<int... i>(std::integer_sequence<int, i...>) {
        (relax_pair<i>(f + a, m, b - a, post + a, run), ...);
      }(std::make_integer_sequence<int, L::q>{});
      std::copy_n(m.rho.begin(), b - a, rho + a);
    }
  }

  // Pass 2 for the pair i, ī = L::opposite[i] (i ≤ ī): post[k·run + x] = f*_k of node x.
  template <int i>
  void relax_pair(const double* __restrict f, const RowMoments<L::dim>& m, int n,
                  double* __restrict post, std::size_t run) const {
    constexpr int o = L::opposite[i];
    if constexpr (o >= i) {
      const double* __restrict fi = f + i * cells;
      const double* __restrict fo = f + o * cells;
      double* __restrict pi = post + i * run;
      double* __restrict po = post + o * run;
      const Collision local = *this;  // a copy: the stores to post cannot alias it
#pragma GCC ivdep
      for (int x = 0; x < n; ++x) {
        std::array<double, L::dim> u, force = local.body_force;
        for (int d = 0; d < L::dim; ++d) u[d] = m.u[d][x];
        if constexpr (field)
          for (int d = 0; d < L::dim; ++d) force[d] = m.force[d][x];
        double a = fi[x], b = fo[x];
        local.template relax_pair_of_node<i>(a, b, m.drho[x], m.uu[x], u, force, m.uf[x]);
        pi[x] = a;
        if constexpr (o != i) po[x] = b;
      }
    }
  }
};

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
  pool_->parallel_for(cells_ / n0, [&](std::size_t row_begin, std::size_t row_end, int) {
    // Two collided rows, the one being collided and the one being streamed:
    // post[i·run + 1 + x] = f*_i of node x, with a spare slot at either end for the periodic
    // wrap along x (plan_row), and the nodes' densities. A row of D3Q15 at n = 96 takes 12 KB,
    // of D2Q9 at n = 1024 74 KB (in L2).
    const std::size_t run = n0 + 2;
    std::array<std::vector<double>, 2> post{std::vector<double>(q * run),
                                            std::vector<double>(q * run)};
    std::array<std::vector<double>, 2> rho{std::vector<double>(n0), std::vector<double>(n0)};
    std::array<std::array<RowLink, q>, 2> links;
    RowMoments<dim> moments(kChunk);
    // Row r is collided piece by piece while the pieces of row r − 1 are streamed to B: the
    // stores to B then overlap the collision's arithmetic. Streaming a whole row after its
    // collision stalled the core on the burst of stores (D2Q9 1024² +25 %, D3Q15 96³ +10 %
    // measured, docs/benchmarks.md).
    for (std::size_t row = row_begin; row <= row_end; ++row) {
      const int now = row & 1, before = 1 - now;
      const std::size_t base = row * n0;
      for (int a = 0; a < n0; a += kChunk) {
        const int b = std::min(a + kChunk, n0);
        if (row < row_end)
          collision.collide(f_.data() + base, base, a, b, post[now].data() + 1, run,
                            rho[now].data(), moments);
        if (row > row_begin)
          stream_piece(links[before], post[before].data() + 1, rho[before].data(), a, b, run,
                       non_temporal);
      }
      if (row < row_end) plan_row(row, post[now].data() + 1, rho[now].data(), links[now]);
    }
    store_fence();
  });
}

template <class L>
void Fluid<L>::plan_row(std::size_t row, double* post, const double* rho,
                        std::array<RowLink, q>& links) {
  const int n0 = grid_.n[0];
  const std::size_t run = n0 + 2, base = row * n0;
  double* dst = f_next_.data();
  const std::array<int, dim> x = grid_.coordinates(base);
  for (int i = 0; i < q; ++i) {
    double* p = post + i * run;  // p[x]: f*_i of node x
    RowLink& link = links[i];
    // The faces that the row's links in direction i cross along y (and z): the same for every
    // node of the row. A wall wins over the other faces (the highest axis's wall velocity), then
    // an open face.
    std::array<int, dim> to = x;
    const Face<dim>* wall = nullptr;
    bool open = false;
    for (int a = 1; a < dim; ++a) {
      to[a] += L::c[i][a];
      const int side = to[a] < 0 ? 0 : (to[a] >= grid_.n[a] ? 1 : -1);
      if (side < 0) continue;
      const Face<dim>& face = boundaries_.face(a, side);
      switch (face.type) {
        case BoundaryType::periodic: to[a] += side == 0 ? grid_.n[a] : -grid_.n[a]; break;
        case BoundaryType::wall: wall = &face; break;
        case BoundaryType::open: open = true; break;
      }
    }
    if (wall) {  // the whole row reflects into itself
      link = {RowLink::reflect, L::opposite[i] * cells_ + base, 0, n0,
              dot_e<L>(i, wall->wall_velocity_lu)};
      continue;
    }
    // Along x only the end node's link (x + e_ix outside the box) can cross a face.
    const int cx = L::c[i][0];
    bool wrap = false;
    if (cx != 0) {
      const int end = cx > 0 ? n0 - 1 : 0;
      const Face<dim>& face = boundaries_.face(0, cx > 0 ? 1 : 0);
      if (face.type == BoundaryType::wall)
        dst[L::opposite[i] * cells_ + base + end] =
            reflected<L>(i, p[end], rho[end], dot_e<L>(i, face.wall_velocity_lu));
      wrap = face.type == BoundaryType::periodic && !open;
      if (wrap) p[end - cx * n0] = p[end];  // the spare slot read by x' = end + e_ix ∓ n0
    }
    if (open) {  // dropped: fill_open_faces supplies the populations entering there
      link = {RowLink::drop, 0, 0, 0, 0.0};
      continue;
    }
    // Node x goes to x' = x + e_ix of the target row, so x' reads p[x' − e_ix]. With the wrap
    // the copy is the whole target row.
    const int first = wrap || cx <= 0 ? 0 : 1, count = wrap ? n0 : n0 - (cx != 0);
    link = {RowLink::shift, i * cells_ + grid_.index(to), first, count, 0.0};
  }
}

template <class L>
void Fluid<L>::stream_piece(const std::array<RowLink, q>& links, double* post, const double* rho,
                            int a, int b, std::size_t run, bool non_temporal) {
  double* dst = f_next_.data();
  for (int i = 0; i < q; ++i) {
    const RowLink& link = links[i];
    double* p = post + i * run;
    switch (link.kind) {
      case RowLink::reflect:
        for (int k = a; k < b; ++k) p[k] = reflected<L>(i, p[k], rho[k], link.cu);
        stream_copy(dst + link.dst + a, p + a, b - a, non_temporal);
        break;
      case RowLink::shift: {
        // Target nodes [lo, hi) of this piece; a piece of whole cache lines of B (kChunk a
        // multiple of 8, rows 64-byte aligned where n0 is a multiple of 8) is written by one
        // run of non-temporal stores.
        const int lo = std::max(a, link.first), hi = std::min(b, link.first + link.count);
        if (lo < hi) stream_copy(dst + link.dst + lo, p + lo - L::c[i][0], hi - lo, non_temporal);
        break;
      }
      case RowLink::drop: break;
    }
  }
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
