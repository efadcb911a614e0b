// CUDA implementation of GpuDem (gpu_dem.hpp). The physics is the host/device code of common/
// (contact_kinematics.hpp → contact_model.hpp → the laws; walls.hpp; integrator.hpp;
// energy.hpp), called here exactly as DemSystem calls it. Only the data layout and the
// neighbour search are the GPU's own.
//
// Choices, and why:
//  - Full neighbour lists (each pair in both partners' lists). A step is DemSystem's two phases as
//    two kernels: contact_forces (one thread per contact: each pair once, at the entry of its
//    lower id, with that entry's history, and each wall slot of each particle, with its history;
//    forces stored per slot and at both entries of the pair, negated at the partner's) and
//    gather_and_integrate (one thread per particle: it sums its wall forces in slot order, then
//    its pair forces in list order, all read from its own slots and list, then Eq. 2.11–2.12).
//    A thread per contact, not per particle, because a particle's contacts in one thread are a
//    long serial chain of dependent divisions and square roots, and at 6000–20000 particles
//    there are too few threads to hide it (measured: ~29 µs a step at 6000 discs, any N, with
//    everything per particle; ~16 µs with the pairs per entry but the walls still per particle;
//    session 22's whole step in one kernel per particle, each pair evaluated by both partners:
//    15 against 8.3 µs at 6000 discs, 50 against 10.6 µs in the packed die3d_20000).
//  - contact_forces runs over compact work lists made at each rebuild: the entries a particle
//    owns (partner with a larger id: the head of its list), as items that also name both
//    particles and the partner's entry, and its occupied wall slots, found by per-particle
//    counts and exclusive scans. No thread idles on a pair's second entry or on an
//    empty slot, and the host knows both list lengths from the scans' totals.
//  - Each list is ordered by partner id: first the partners with a larger id, then the smaller
//    ones, both ascending, which is the order in which DemSystem sums a particle's pair forces.
//    The sum is then independent of when the list was rebuilt and of the cell order, so runs are
//    deterministic and a restart continues bit for bit (per GPU).
//  - Particles are reordered by cell at every rebuild (CUB radix sort): the partners of the
//    particles of a warp are near each other in memory, so their loads hit L1/L2.
//  - State double-buffered (step n read from one buffer, n+1 written to the other; a graph's
//    steps alternate them). The kernels read their arrays and list lengths through a DeviceView
//    kept in device memory, so the CUDA graphs (2^k steps each, captured once) stay valid
//    across rebuilds.
//  - What a step moves per contact is laid out for 128-bit loads and stores: histories padded to
//    16-byte records (StoredHistory), 3D results as one 48-byte record (ResultSlots), and a
//    history known to be the default (a listed pair that does not touch) is not loaded at all
//    (pair_has_history). The packed die3d_20000 step: 15.9 → 14.2 µs on the H100.
//  - Which list entries touch is a bit mask per particle (touching_mask.hpp): contact_forces
//    sets the bits of the pairs that touch, and gather_and_integrate reads the mask with the
//    particle's own state and then loads the results of the touching entries only.
//  - The graphs launch each step kernel as a programmatic dependent of the one before (sm_90):
//    its blocks are resident while that one runs, load what the kernel two back or a rebuild
//    wrote, and wait only for what the one before writes. The packed die3d_20000 step: 13.2 →
//    10.6 µs on the H100 with the masks and the next point (docs/benchmarks.md, session 21).
//  - A pair without a history did not touch in the last step: contact_forces loads its
//    velocities and spins only if the positions say it touches now.
//  - The rebuild test needs the largest displacement; reading it back every step would stall.
//    It is read back after each batch of steps, the batch length chosen so that no particle can
//    move from the last measured displacement past TOL at twice the largest speed measured
//    (adaptive, ≤ kMaxBatch steps); a moving wall's rebuild step is known on the host.
#include <cuda_profiler_api.h>
#include <cuda_runtime.h>

#include <algorithm>
#include <cmath>
#include <cub/block/block_reduce.cuh>
#include <cub/device/device_radix_sort.cuh>
#include <cub/device/device_reduce.cuh>
#include <cub/device/device_scan.cuh>
#include <bit>
#include <map>
#include <numeric>
#include <vector>

#include "pfdem/core/errors.hpp"
#include "pfdem/core/log.hpp"
#include "pfdem/core/timer.hpp"
#include "pfdem/dem/contact_kinematics.hpp"
#include "pfdem/dem/energy.hpp"
#include "pfdem/dem/integrator.hpp"
#include "src/gpu/touching_mask.hpp"
#include "src/gpu/gpu_dem.hpp"

namespace pfdem::ch2 {

namespace {

using dem::ContactHistory;
using dem::PairMaterial;
using dem::WallGeometry;

// The host and device passes of nvcc and g++ must agree on the layout of what is copied.
static_assert(sizeof(ContactHistory<2>) == 96 && sizeof(ContactHistory<3>) == 104,
              "ContactHistory layout differs between compilers");

constexpr int kBlock = 128;          // threads per block (contact_forces: 32 was no faster)
// gather_and_integrate: one warp per block. Its 20000 threads in 3D are 157 blocks of 128 for 132
// SMs, so 25 SMs ran two blocks and the rest one; as 625 single-warp blocks the SMs hold 4 or 5
// warps each (the packed die3d_20000 step 0.7 % faster on the H100, die2d_60000 2 %).
constexpr int kGatherBlock = 32;
constexpr int kMaxWallSlots = 8;     // wall candidates per particle (gap < 2 TOL), checked
constexpr long long kMaxBatch = 256; // steps between two read-backs of the rebuild test
constexpr int kMaxGraphLog = 8;      // graphs of 1, 2, 4, ..., 256 steps

void check(cudaError_t e, const char* what) {
  if (e != cudaSuccess)
    throw RuntimeFailure(format("CUDA error in {}: {}", what, cudaGetErrorString(e)));
}
#define PFDEM_CUDA(call) check((call), #call)

// Device buffer of T (no construction: plain data).
template <class T>
class Buffer {
 public:
  Buffer() = default;
  ~Buffer() { cudaFree(data_); }
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;
  void reserve(size_t n) {  // keeps nothing: callers refill after growing
    if (n <= capacity_) return;
    cudaFree(data_);
    data_ = nullptr;
    capacity_ = std::max<size_t>(n + n / 4, 16);
    PFDEM_CUDA(cudaMalloc(&data_, capacity_ * sizeof(T)));
  }
  void upload(const std::vector<T>& host) {
    reserve(host.size());
    if (!host.empty())
      PFDEM_CUDA(cudaMemcpy(data_, host.data(), host.size() * sizeof(T), cudaMemcpyHostToDevice));
  }
  std::vector<T> download(size_t n) const {  // waits for all device work first
    std::vector<T> host(n);
    PFDEM_CUDA(cudaDeviceSynchronize());
    if (n > 0) PFDEM_CUDA(cudaMemcpy(host.data(), data_, n * sizeof(T), cudaMemcpyDeviceToHost));
    return host;
  }
  T* get() const { return data_; }
  size_t bytes() const { return capacity_ * sizeof(T); }
  void swap(Buffer& o) {
    std::swap(data_, o.data_);
    std::swap(capacity_, o.capacity_);
  }

 private:
  T* data_ = nullptr;
  size_t capacity_ = 0;
};

// What the check kernel and the contact kernel report back (non-negative doubles are kept as
// their bit patterns, whose integer order is their order, so atomicMax works on them).
struct Monitor {
  unsigned long long max_displacement2 = 0, max_speed2 = 0, max_overlap_ratio = 0;
  int flags = 0;
  int particle = -1;  // id of a particle named by a flag
};
enum Flag : int { non_finite = 1, out_of_domain = 2, wall_slots_full = 4, asymmetric_list = 8 };

// A pair in the work list of contact_forces: its entry in the lower id's list, the two particles
// and the pair's entry in the partner's list (all a thread needs to find, in one load).
struct alignas(16) PairItem {  // one 16-byte load
  uint32_t entry, owner, partner, mirror;
};

// A contact's history as the GPU stores it: padded to a multiple of 16 bytes and 16-byte
// aligned (3D: 104 → 112 B), so that contact_forces loads and stores it in 128-bit words, 7
// instead of 13 (2D: 6 instead of 12).
template <int Dim>
struct alignas(16) StoredHistory : ContactHistory<Dim> {
  StoredHistory() = default;
  PFDEM_HD StoredHistory(const ContactHistory<Dim>& h) : ContactHistory<Dim>(h) {}
};
static_assert(sizeof(StoredHistory<2>) == 96 && sizeof(StoredHistory<3>) == 112);

// A contact's force on the particle of a list entry or wall slot, and its lever term.
template <int Dim>
struct alignas(16) EntryResult {
  Vec<Dim> force;
  Angular<Dim> arm;
};
static_assert(sizeof(EntryResult<3>) == 48);

// Where contact_forces leaves each entry's (and wall slot's) result for gather_and_integrate.
// 3D: one 48-byte record, 3 128-bit words instead of 6 64-bit ones in two arrays (the packed
// die3d_20000 step 3.5 % faster on the H100). 2D: the force (16 B) and the lever (8 B) stay in
// two arrays: a record would be padded from 24 to 32 B, and the packed die2d_60000 bed, which
// moves far more bytes, was then 5 % slower (docs/benchmarks.md, 2026-12-22 session 19).
template <int Dim>
struct ResultSlots;
template <>
struct ResultSlots<3> {
  EntryResult<3>* record = nullptr;
};
template <>
struct ResultSlots<2> {
  Vec<2>* force = nullptr;
  double* arm = nullptr;
};

template <int Dim>
struct DeviceView {
  uint32_t n = 0, materials = 0, walls = 0;
  uint32_t owned_pairs = 0, listed_walls = 0;  // lengths of the work lists pair_item, wall_entry
  uint32_t touching_words = 1;                 // words of a particle's touching mask
  uint32_t* id = nullptr;
  Vec<Dim>* x[2] = {};
  Vec<Dim>* v[2] = {};
  Angular<Dim>* w[2] = {};
  double *radius = nullptr, *mass = nullptr, *inertia = nullptr;
  int32_t* material = nullptr;
  Vec<Dim>* external_force = nullptr;
  Vec<Dim>* force = nullptr;
  Vec<Dim>* reference = nullptr;
  uint32_t* start = nullptr;
  uint32_t* partner = nullptr;
  StoredHistory<Dim>* history = nullptr;
  // Per list entry: the particle whose list it is, and the pair's force on that particle and its
  // lever term (written at both entries by the thread of the pair's lower id when they touch).
  uint32_t* owner = nullptr;
  ResultSlots<Dim> pair_result;
  // Per particle, touching_words words: the bits of its list entries that touch in this step
  // (touching_mask.hpp); set by contact_forces, cleared by gather_and_integrate.
  unsigned long long* touching = nullptr;
  // Per particle (n + 1, exclusive scan): where its owned pairs start in pair_item; the first
  // pair_start[s + 1] − pair_start[s] entries of its list are the pairs it owns.
  uint32_t* pair_start = nullptr;
  PairItem* pair_item = nullptr;   // [owned_pairs]: each pair once, at its lower id
  // [owned_pairs]: 0 when the pair's stored history is the default one, which contact_forces
  // then does not load (in a packed 3D die 4 in 5 listed pairs do not touch).
  uint8_t* pair_has_history = nullptr;
  uint32_t* wall_entry = nullptr;  // [listed_walls]: s × kMaxWallSlots + slot, occupied slots
  // Per wall slot [n × kMaxWallSlots], −1: empty; its history, and in each step the wall's force
  // on the particle, its lever term and whether it touches.
  int32_t* wall_slot = nullptr;
  StoredHistory<Dim>* wall_history = nullptr;
  ResultSlots<Dim> wall_result;
  uint8_t* wall_touching = nullptr;
  uint32_t* contacts = nullptr;  // per particle: pair contacts it is first in | wall contacts << 16
  const PairMaterial* pair_material = nullptr;
  const WallGeometry<Dim>* wall = nullptr;
  double* time = nullptr;  // [2], with the state buffers
  dem::CentralDifference integrator;
  Vec<Dim> gravity;
  double tolerance = 0;
  // Cell grid of the neighbour search (cells ≥ 2 (R_max + TOL): a 3^Dim stencil suffices).
  Vec<Dim> lo;
  double cell_size[Dim] = {};
  int cells[Dim] = {};
  uint32_t* cell_start = nullptr;
  uint32_t* cell_end = nullptr;
  Monitor* monitor = nullptr;
};

// A 16-byte aligned record (StoredHistory, EntryResult) in 128-bit loads and stores: the
// compiler copies such structs member by member, in 64-bit words.
template <class T>
__device__ inline T load_words(const T* at) {
  static_assert(alignof(T) >= 16 && sizeof(T) % 16 == 0);
  double2 word[sizeof(T) / 16];
  const double2* from = reinterpret_cast<const double2*>(at);
#pragma unroll
  for (size_t k = 0; k < sizeof(T) / 16; ++k) word[k] = from[k];
  T value;
  memcpy(&value, word, sizeof value);
  return value;
}
template <class T>
__device__ inline void store_words(T* at, const T& value) {
  static_assert(alignof(T) >= 16 && sizeof(T) % 16 == 0);
  double2 word[sizeof(T) / 16];
  memcpy(word, &value, sizeof value);
  double2* to = reinterpret_cast<double2*>(at);
#pragma unroll
  for (size_t k = 0; k < sizeof(T) / 16; ++k) to[k] = word[k];
}
__device__ inline void store_result(const ResultSlots<3>& at, size_t k, const EntryResult<3>& r) {
  store_words(at.record + k, r);
}
__device__ inline void store_result(const ResultSlots<2>& at, size_t k, const EntryResult<2>& r) {
  at.force[k] = r.force;
  at.arm[k] = r.arm;
}
__device__ inline EntryResult<3> load_result(const ResultSlots<3>& at, size_t k) {
  return load_words(at.record + k);
}
__device__ inline EntryResult<2> load_result(const ResultSlots<2>& at, size_t k) {
  return {at.force[k], at.arm[k]};
}

// Whether h is ContactHistory{} to the bit, member by member (the 2D struct has padding).
struct BitsDiffer {
  bool* differ;
  template <class T>
  PFDEM_HD void operator()(const T& a, const T& b) const {
    static_assert(sizeof(T) == sizeof(uint64_t));
    uint64_t x, y;
    memcpy(&x, &a, sizeof x);
    memcpy(&y, &b, sizeof y);
    *differ = *differ || x != y;
  }
};
template <int Dim>
__device__ inline bool is_default_history(const ContactHistory<Dim>& h) {
  const ContactHistory<Dim> d{};
  bool differ = false;
  dem::for_each_member(BitsDiffer{&differ}, h, d);
  return !differ;
}

template <int Dim>
__device__ inline ContactHistory<Dim> load_history(const StoredHistory<Dim>* at) {
  return load_words(at);
}
template <int Dim>
__device__ inline void store_history(StoredHistory<Dim>* at, const ContactHistory<Dim>& h) {
  store_words(at, StoredHistory<Dim>(h));
}

// Order of a particle's list (the summation order of DemSystem): partners q > p ascending, then
// q < p ascending.
__host__ __device__ inline uint32_t list_key(uint32_t p, uint32_t q, uint32_t n) {
  return q > p ? q - p - 1 : q + n - p - 1;
}

struct MaxOp {
  __device__ double operator()(double a, double b) const { return fmax(a, b); }
};

// The atomic only when `value` exceeds `known`, a value *target held earlier (it only grows).
__device__ inline void atomic_max_bits(unsigned long long* target, double value,
                                       unsigned long long known) {
  const auto bits = (unsigned long long)__double_as_longlong(value);
  if (bits > known) atomicMax(target, bits);
}
__device__ inline void atomic_max_bits(unsigned long long* target, double value) {
  atomic_max_bits(target, value, *target);
}

template <int Dim>
__device__ inline int cell_of(const DeviceView<Dim>& V, const Vec<Dim>& x, int d) {
  return min(max(int(floor((x[d] - V.lo[d]) / V.cell_size[d])), 0), V.cells[d] - 1);
}
template <int Dim>
__device__ inline uint32_t cell_index(const DeviceView<Dim>& V, const int (&c)[Dim]) {
  uint32_t index = 0;
  for (int d = Dim - 1; d >= 0; --d) index = index * uint32_t(V.cells[d]) + uint32_t(c[d]);
  return index;
}

// Calls f(t) for every particle t ≠ s in the 3^Dim cells around s with gap < 2 TOL: the list
// criterion of LinkedCells (linked_cells.hpp).
template <int Dim, class F>
__device__ inline void for_each_candidate(const DeviceView<Dim>& V, uint32_t s, int c, F&& f) {
  const Vec<Dim> xs = V.x[c][s];
  const double rs = V.radius[s];
  int lo[Dim], hi[Dim], cell[Dim];
  for (int d = 0; d < Dim; ++d) {
    const int k = cell_of(V, xs, d);
    lo[d] = max(k - 1, 0);
    hi[d] = min(k + 1, V.cells[d] - 1);
    cell[d] = lo[d];
  }
  while (true) {
    const uint32_t b = cell_index<Dim>(V, cell);
    const uint32_t begin = V.cell_start[b];
    if (begin != 0xffffffffu) {
      for (uint32_t t = begin; t < V.cell_end[b]; ++t) {
        if (t == s) continue;
        const double reach = rs + V.radius[t] + 2 * V.tolerance;
        if (squared_norm(V.x[c][t] - xs) < reach * reach) f(t);
      }
    }
    int d = 0;
    for (; d < Dim; ++d) {
      if (++cell[d] <= hi[d]) break;
      cell[d] = lo[d];
    }
    if (d == Dim) return;
  }
}

// ---- rebuild kernels --------------------------------------------------------------------

template <int Dim>
__global__ void cell_keys(const DeviceView<Dim>* view, int c, const Vec<Dim> hi,
                          uint32_t* key, uint32_t* order) {
  const DeviceView<Dim>& V = *view;
  const uint32_t s = blockIdx.x * blockDim.x + threadIdx.x;
  if (s >= V.n) return;
  const Vec<Dim> x = V.x[c][s];
  bool inside = true;
  for (int d = 0; d < Dim; ++d) inside &= x[d] >= V.lo[d] && x[d] <= hi[d];
  if (!inside) {
    atomicOr(&V.monitor->flags, out_of_domain);
    V.monitor->particle = int(V.id[s]);
  }
  int cell[Dim];
  for (int d = 0; d < Dim; ++d) cell[d] = cell_of(V, x, d);
  key[s] = cell_index<Dim>(V, cell);
  order[s] = s;
}

// out[s] = in[order[s]] for `width` consecutive items per particle.
template <class T>
__global__ void gather(const T* in, T* out, const uint32_t* order, uint32_t n, int width) {
  const uint32_t s = blockIdx.x * blockDim.x + threadIdx.x;
  if (s >= n) return;
  for (int k = 0; k < width; ++k) out[size_t(s) * width + k] = in[size_t(order[s]) * width + k];
}

__global__ void position_of_id(const uint32_t* id, uint32_t* position, uint32_t n) {
  const uint32_t s = blockIdx.x * blockDim.x + threadIdx.x;
  if (s < n) position[id[s]] = s;
}

__global__ void cell_ranges(const uint32_t* key, uint32_t* cell_start, uint32_t* cell_end,
                            uint32_t n) {
  const uint32_t s = blockIdx.x * blockDim.x + threadIdx.x;
  if (s >= n) return;
  if (s == 0 || key[s - 1] != key[s]) cell_start[key[s]] = s;
  if (s == n - 1 || key[s + 1] != key[s]) cell_end[key[s]] = s + 1;
}

// Counts the neighbours of each particle (all, and those with a larger id: the pairs it owns)
// and rebuilds its wall slots (walls present with gap < 2 TOL, ascending wall index as
// DemSystem, histories carried over by wall index), counting them too.
template <int Dim>
__global__ void count_neighbours(const DeviceView<Dim>* view, int c, uint32_t* count,
                                 uint32_t* owned_count, uint32_t* wall_count,
                                 const int32_t* old_slots, const StoredHistory<Dim>* old_histories) {
  const DeviceView<Dim>& V = *view;
  const uint32_t s = blockIdx.x * blockDim.x + threadIdx.x;
  if (s >= V.n) return;
  const uint32_t p = V.id[s];
  uint32_t k = 0, owned = 0;
  for_each_candidate<Dim>(V, s, c, [&](uint32_t t) {
    ++k;
    owned += V.id[t] > p;
  });
  count[s] = k;
  owned_count[s] = owned;

  int32_t* slot = V.wall_slot + size_t(s) * kMaxWallSlots;
  StoredHistory<Dim>* history = V.wall_history + size_t(s) * kMaxWallSlots;
  const int32_t* old_slot = old_slots + size_t(s) * kMaxWallSlots;
  const StoredHistory<Dim>* old_history = old_histories + size_t(s) * kMaxWallSlots;
  const double t = V.time[c];
  int used = 0, read = 0;  // old and new slots both ascending in wall index
  for (uint32_t w = 0; w < V.walls; ++w) {
    Vec<Dim> n;
    if (!V.wall[w].present(t) || V.wall[w].gap(V.x[c][s], V.radius[s], t, n) >= 2 * V.tolerance)
      continue;
    if (used == kMaxWallSlots) {
      atomicOr(&V.monitor->flags, wall_slots_full);
      V.monitor->particle = int(V.id[s]);
      break;
    }
    while (read < kMaxWallSlots && old_slot[read] >= 0 && uint32_t(old_slot[read]) < w) ++read;
    const bool kept = read < kMaxWallSlots && old_slot[read] == int32_t(w);
    history[used] = kept ? old_history[read] : StoredHistory<Dim>{};
    slot[used++] = int32_t(w);
  }
  for (int j = used; j < kMaxWallSlots; ++j) slot[j] = -1;
  wall_count[s] = uint32_t(used);
}

// Fills each list, orders it by partner id, carries the histories over from the old list of
// the same particle (found through old_position[id], its partners' ids through old_id) and
// writes the particle's items of the wall work list of contact_forces: its occupied wall slots
// (wall_start: scan of the slot counts). Its pairs are listed by pair_items.
template <int Dim>
__global__ void fill_neighbours(const DeviceView<Dim>* view, int c, const uint32_t* old_position,
                                const uint32_t* old_start, const uint32_t* old_partner,
                                const uint32_t* old_id, const StoredHistory<Dim>* old_history,
                                const uint32_t* wall_start) {
  const DeviceView<Dim>& V = *view;
  const uint32_t s = blockIdx.x * blockDim.x + threadIdx.x;
  if (s >= V.n) return;
  const uint32_t begin = V.start[s], end = V.start[s + 1];
  uint32_t k = begin;
  for_each_candidate<Dim>(V, s, c, [&](uint32_t t) { V.partner[k++] = t; });
  for (uint32_t e = begin; e < end; ++e) V.owner[e] = s;
  const uint32_t p = V.id[s];
  for (uint32_t a = begin + 1; a < end; ++a) {  // insertion sort: lists are short
    const uint32_t t = V.partner[a];
    const uint32_t key = list_key(p, V.id[t], V.n);
    uint32_t b = a;
    for (; b > begin && list_key(p, V.id[V.partner[b - 1]], V.n) > key; --b)
      V.partner[b] = V.partner[b - 1];
    V.partner[b] = t;
  }
  const uint32_t op = old_position[p];
  uint32_t a = old_start[op];
  const uint32_t a_end = old_start[op + 1];
  for (uint32_t e = begin; e < end; ++e) {
    const uint32_t key = list_key(p, V.id[V.partner[e]], V.n);
    while (a < a_end && list_key(p, old_id[old_partner[a]], V.n) < key) ++a;
    const bool kept = a < a_end && list_key(p, old_id[old_partner[a]], V.n) == key;
    V.history[e] = kept ? old_history[a] : StoredHistory<Dim>{};
  }
  const uint32_t slots = wall_start[s], used = wall_start[s + 1] - slots;
  for (uint32_t j = 0; j < used; ++j) V.wall_entry[slots + j] = s * kMaxWallSlots + j;
}

// The pair work list of contact_forces: for each entry a particle owns (the head of its ordered
// list, pair_start), its item, with the entry where the same pair sits in the partner's list
// (lists are short: a scan).
template <int Dim>
__global__ void pair_items(const DeviceView<Dim>* view, uint32_t entries) {
  const DeviceView<Dim>& V = *view;
  const uint32_t e = blockIdx.x * blockDim.x + threadIdx.x;
  if (e >= entries) return;
  const uint32_t s = V.owner[e], o = V.partner[e];
  uint32_t m = V.start[o];
  const uint32_t end = V.start[o + 1];
  while (m < end && V.partner[m] != s) ++m;
  if (m == end) {  // cannot happen: the list criterion is symmetric
    atomicOr(&V.monitor->flags, asymmetric_list);
    V.monitor->particle = int(V.id[s]);
    m = e;
  }
  const uint32_t rank = e - V.start[s], first = V.pair_start[s];
  if (rank < V.pair_start[s + 1] - first) {
    V.pair_item[first + rank] = PairItem{e, s, o, m};
    V.pair_has_history[first + rank] = !is_default_history<Dim>(V.history[e]);
  }
}

template <int Dim>
__global__ void set_reference(const DeviceView<Dim>* view, int c) {
  const DeviceView<Dim>& V = *view;
  const uint32_t s = blockIdx.x * blockDim.x + threadIdx.x;
  if (s < V.n) V.reference[s] = V.x[c][s];
}

// ---- the step ---------------------------------------------------------------------------

// Takes a value (doubles: a number, a vector, a body's state, a pair material) as the inputs of
// an empty asm statement, so that its loads are issued at this point: the compiler would
// otherwise sink them into the branch that uses them, where they wait one memory latency more.
// No instruction is emitted.
template <class T>
__device__ inline void issue_here(const T& value) {
  static_assert(sizeof(T) % sizeof(double) == 0, "a value made of doubles");
  const double* part = reinterpret_cast<const double*>(&value);
#pragma unroll
  for (size_t k = 0; k < sizeof(T) / sizeof(double); ++k) asm volatile("" ::"d"(part[k]));
}
__device__ inline void issue_here(uint32_t value) { asm volatile("" ::"r"(value)); }
__device__ inline void issue_here(unsigned long long value) { asm volatile("" ::"l"(value)); }

// Programmatic dependent launch (sm_90): the graphs launch each step kernel as a dependent of
// the one before, so that its blocks are resident and waiting when that one ends, instead of
// being launched then. A kernel waits for the one before it to complete (and its stores to be
// visible) before it reads what that one writes, and lets the next one launch only after that
// wait: the kernel two back has then completed, so what it wrote may be read before the wait.
// Launched without the attribute (outside the graphs), both are no-ops.
__device__ inline void wait_for_previous_kernel() {
#if __CUDA_ARCH__ >= 900
  asm volatile("griddepcontrol.wait;" ::: "memory");
#endif
}
__device__ inline void let_next_kernel_launch() {
#if __CUDA_ARCH__ >= 900
  asm volatile("griddepcontrol.launch_dependents;" ::: "memory");
#endif
}

// Marks entry `rank` of particle p's list as touching in this step.
template <int Dim>
__device__ inline void mark_touching(const DeviceView<Dim>& V, uint32_t p, uint32_t rank) {
  atomicOr(V.touching + size_t(p) * V.touching_words + TouchingMask::word_of(rank),
           (unsigned long long)TouchingMask::bit_of(rank));
}

// A step is two kernels, the two phases of DemSystem::step_with:
//  contact_forces, one thread per contact, over the work lists: first the owned pairs, each
//    evaluated once, at the entry of its lower id (as DemSystem evaluates pair i < j), with that
//    entry's history, then the occupied wall slots, each with its history; results stored per
//    entry (both entries of the pair) and per slot;
//  gather_and_integrate, one thread per particle: the sum of its wall forces in slot order and
//    of its pair forces in its list's order (DemSystem's orders), then Eq. 2.11–2.12.
// Both read the state of step n from buffer c; the second writes step n + 1 to buffer 1 − c.
//    (contact_forces strides over its items: its grid is fixed when the graphs are captured,
//    and the lists' lengths change at each rebuild.)
template <int Dim, class Model>
__global__ void __launch_bounds__(kBlock) contact_forces(const DeviceView<Dim>* __restrict__ view,
                                                         Model law, int c) {
  const DeviceView<Dim>& V = *view;
  const uint32_t pairs = V.owned_pairs, items = pairs + V.listed_walls;
  double worst = 0;
  dem::ContactResult<Dim> r;
  // What a contact reads of the lists, histories and materials is written two kernels back at
  // most (the last contact_forces, or a rebuild): its first item loads it before the wait for
  // the state of step n, which the gather before writes.
  // The largest overlap ratio so far is read before the wait too: it only grows within a graph
  // (the host resets it between graphs), and the warp's test before its atomic at the end then
  // waits for no load (the packed die3d_20000 step −1.2 % on the H100, docs/benchmarks.md,
  // session 21).
  const unsigned long long worst_so_far = V.monitor->max_overlap_ratio;
  bool waited = false;
  auto wait_once = [&] {
    if (waited) return;
    wait_for_previous_kernel();
    let_next_kernel_launch();
    waited = true;
  };
  // Each item loads all it reads first (the history into a copy), then runs the law on the
  // copies, then stores: no store sits between two loads, so the compiler may issue every load
  // of a contact at once instead of one after another between the law's steps. The kernel waits
  // on memory latency, not bandwidth: this made the packed die2d_60000 step 87 → 37 µs on the
  // H100 (docs/benchmarks.md, 2026-12-22 session 18). The view is __restrict__: the kernel
  // never writes it, so its pointers need not be reloaded after each store.
  for (uint32_t i = blockIdx.x * blockDim.x + threadIdx.x; i < items; i += gridDim.x * blockDim.x) {
    if (i < pairs) {
      const PairItem item = V.pair_item[i];
      const uint32_t e = item.entry, s = item.owner, o = item.partner, m = item.mirror;
      // A default history is known without loading it (a predicated load, no extra latency; 4
      // in 5 listed pairs of the packed die3d_20000 have none: its step −4.8 %, die2d_60000's −4.6 %).
      const bool loaded = V.pair_has_history[i];
      ContactHistory<Dim> h = loaded ? load_history(V.history + e) : ContactHistory<Dim>{};
      // Before the wait: the radii, masses, materials and list starts (a rebuild's) and the
      // history (the last contact_forces'). After it, the state of step n: a pair with a history
      // touched in the last step, and its velocities and spins are loaded with its positions; a
      // pair without one did not (it separated, or never met), and they are loaded only if the
      // positions say it touches now. A new contact then waits one memory latency more, and the
      // other pairs move fewer bytes.
      const double rs = V.radius[s], ro = V.radius[o];
      const uint32_t start_s = V.start[s], start_o = V.start[o];  // for the entries' ranks
      const PairMaterial material =
          V.pair_material[uint32_t(V.material[s]) * V.materials + uint32_t(V.material[o])];
      dem::BodyState<Dim> b1{Vec<Dim>::Zero(), Vec<Dim>::Zero(), zero_angular<Dim>(), rs, V.mass[s]};
      dem::BodyState<Dim> b2{Vec<Dim>::Zero(), Vec<Dim>::Zero(), zero_angular<Dim>(), ro, V.mass[o]};
      issue_here(b1);
      issue_here(b2);
      issue_here(h);
      issue_here(material);
      issue_here(start_s);
      issue_here(start_o);
      wait_once();
      b1.x = V.x[c][s];
      b2.x = V.x[c][o];
      auto load_motion = [&] {
        b1.v = V.v[c][s];
        b1.w = V.w[c][s];
        b2.v = V.v[c][o];
        b2.w = V.w[c][o];
      };
      if (loaded) load_motion();
      issue_here(b1);
      issue_here(b2);
      if (!loaded && !dem::particles_apart(squared_norm(Vec<Dim>(b2.x - b1.x)), rs, ro)) load_motion();
      const bool had_history = h.active();
      const bool touch = dem::particle_contact(law, material, b1, b2, V.integrator.dt, h, r);
      if (touch || had_history) store_history(V.history + e, h);  // otherwise unchanged
      // Stored now: the law's history (touch), the default (a separation), or as before.
      const bool has_history = touch || (loaded && !had_history);
      if (has_history != loaded) V.pair_has_history[i] = has_history;
      // Stored at both entries of the pair, the partner's with the force negated (exact), so
      // that each particle's gather reads its own list contiguously, with no mirror lookup.
      if (touch) {
        store_result(V.pair_result, e, EntryResult<Dim>{r.force_on_1, r.arm});
        store_result(V.pair_result, m, EntryResult<Dim>{-r.force_on_1, r.arm});
        mark_touching(V, s, e - start_s);
        mark_touching(V, o, m - start_o);
        worst = fmax(worst, r.overlap / fmin(rs, ro));
      }
    } else {
      const uint32_t k = V.wall_entry[i - pairs];
      const uint32_t s = k / kMaxWallSlots;
      // A copy, loaded before the wait: through a reference the members were loaded after it,
      // one memory latency more on a wall item's chain (die3d_20000 step −3.6 % in the loose
      // flow, −1.6 % packed, on the H100: docs/benchmarks.md, session 22).
      const WallGeometry<Dim> wall = V.wall[V.wall_slot[k]];
      const double rs = V.radius[s];
      const PairMaterial material =
          V.pair_material[uint32_t(V.material[s]) * V.materials + uint32_t(wall.material)];
      ContactHistory<Dim> h = load_history(V.wall_history + k);
      const double mass = V.mass[s];
      issue_here(wall);
      issue_here(material);
      issue_here(h);
      issue_here(mass);
      wait_once();
      const dem::BodyState<Dim> self{V.x[c][s], V.v[c][s], V.w[c][s], rs, mass};
      const bool had_history = h.active();
      const bool touch =
          dem::wall_contact(law, material, wall, V.time[c], self, V.integrator.dt, h, r);
      if (touch || had_history) store_history(V.wall_history + k, h);
      V.wall_touching[k] = touch;
      if (touch) {
        store_result(V.wall_result, k, EntryResult<Dim>{r.force_on_1, r.arm});
        worst = fmax(worst, r.overlap / rs);
      }
    }
  }
  wait_once();  // a thread without an item too: none lets the next kernel launch before the wait
  // Largest overlap ratio of the warp; one atomic per warp, and only when it is a new maximum.
  for (int offset = 16; offset > 0; offset /= 2)
    worst = fmax(worst, __shfl_down_sync(0xffffffffu, worst, offset));
  if ((threadIdx.x & 31) == 0 && worst > 0)
    atomic_max_bits(&V.monitor->max_overlap_ratio, worst, worst_so_far);
}

// Sums only: the same expressions in the same order as DemSystem (walls in slot order into
// fw, tw; then external force and gravity; then the pairs in list order: f += F for the pairs it
// owns, f += (−F) — which is f −= F to the bit — for the others), so the floating-point results
// are the CPU's. A thread waits for two rounds of loads, not for a chain per entry: its own
// state, wall flags and touching mask, then the results of its touching entries together.
template <int Dim>
__global__ void __launch_bounds__(kGatherBlock) gather_and_integrate(const DeviceView<Dim>* __restrict__ view,
                                                               int c) {
  const DeviceView<Dim>& V = *view;
  const uint32_t s = blockIdx.x * blockDim.x + threadIdx.x;
  if (s >= V.n) return;
  const double rs = V.radius[s], mass = V.mass[s], inertia = V.inertia[s];
  // The state is loaded with the first loads, not after the sums: its loads are then in flight
  // with the others instead of one memory latency after them.
  Vec<Dim> x = V.x[c][s], v = V.v[c][s];
  Angular<Dim> w = V.w[c][s];
  issue_here(x);
  issue_here(v);
  issue_here(w);
  issue_here(inertia);
  // So is where its list's results lie and which of them touch.
  const uint32_t begin = V.start[s];
  const uint32_t owned_end = begin + (V.pair_start[s + 1] - V.pair_start[s]);
  unsigned long long* mask = V.touching + size_t(s) * V.touching_words;
  issue_here(owned_end);
  // All of the above is written by the kernel two back at most (the last gather, or a rebuild).
  wait_for_previous_kernel();  // contact_forces of this step
  let_next_kernel_launch();
  const unsigned long long first_word = mask[0];
  issue_here(first_word);

  // Empty slots read 0: the rebuild clears every flag, and only listed slots are written.
  Vec<Dim> fw = Vec<Dim>::Zero();
  Angular<Dim> tw = zero_angular<Dim>();
  static_assert(kMaxWallSlots == 8, "the wall flags of a particle are read as one 64-bit word");
  const uint64_t wall_flags = reinterpret_cast<const uint64_t*>(V.wall_touching)[s];
  uint32_t wall_contacts = 0;
  if (wall_flags != 0) {
#pragma unroll
    for (int j = 0; j < kMaxWallSlots; ++j) {
      const size_t k = size_t(s) * kMaxWallSlots + j;
      if (!((wall_flags >> (8 * j)) & 0xffu)) continue;
      const EntryResult<Dim> result = load_result(V.wall_result, k);
      fw += result.force;
      tw += rs * result.arm;
      ++wall_contacts;
    }
  }

  Vec<Dim> f = fw + V.external_force[s] + mass * V.gravity;
  Angular<Dim> arm = zero_angular<Dim>();
  uint32_t pair_contacts = 0;
  // The results of the touching entries only, up to kBatch at once, in list order. Loading
  // every entry's result took one round of loads per 8 entries (3D lists reach 37), and in the
  // packed 3D die 5 in 6 of those loads were of entries that do not touch (docs/benchmarks.md,
  // sessions 20 and 21).
  constexpr uint32_t kBatch = 8;
  auto add_touching = [&](unsigned long long bits, uint32_t first_entry) {
    while (bits != 0) {
      uint32_t at[kBatch];
      bool valid[kBatch];
#pragma unroll
      for (uint32_t b = 0; b < kBatch; ++b) {
        valid[b] = bits != 0;
        at[b] = first_entry + (valid[b] ? uint32_t(__ffsll((long long)bits) - 1) : 0u);
        bits &= bits - 1;
      }
      EntryResult<Dim> result[kBatch];
#pragma unroll
      for (uint32_t b = 0; b < kBatch; ++b)
        if (valid[b]) result[b] = load_result(V.pair_result, at[b]);
#pragma unroll
      for (uint32_t b = 0; b < kBatch; ++b) {
        if (!valid[b]) continue;
        f += result[b].force;
        arm += result[b].arm;
        pair_contacts += at[b] < owned_end;
      }
    }
  };
  // Lists longer than 64 entries (words after the first) are rare: none in the thesis's cases.
  // Each word is cleared once read, for the next step's contact_forces.
  if (first_word != 0) mask[0] = 0;
  add_touching(first_word, begin);
  for (uint32_t k = 1; k < V.touching_words; ++k) {
    const unsigned long long bits = mask[k];
    if (bits == 0) continue;
    mask[k] = 0;
    add_touching(bits, begin + TouchingMask::rank_of(k, 0));
  }
  const Angular<Dim> torque = tw + rs * arm;
  V.integrator.template update<Dim>(mass, inertia, f, torque, x, v, w);
  V.force[s] = f;
  V.x[1 - c][s] = x;
  V.v[1 - c][s] = v;
  V.w[1 - c][s] = w;
  V.contacts[s] = pair_contacts | (wall_contacts << 16);
  if (s == 0) V.time[1 - c] = V.time[c] + V.integrator.dt;
}

// Largest displacement since the rebuild and largest speed (CUB block reduction, one atomic per
// block); non-finite states are flagged.
template <int Dim>
__global__ void __launch_bounds__(kBlock) check_state(const DeviceView<Dim>* view, int c) {
  using Reduce = cub::BlockReduce<double, kBlock>;
  __shared__ typename Reduce::TempStorage storage;
  const DeviceView<Dim>& V = *view;
  const uint32_t s = blockIdx.x * blockDim.x + threadIdx.x;
  double d2 = 0, v2 = 0;
  if (s < V.n) {
    d2 = squared_norm(V.x[c][s] - V.reference[s]);
    v2 = squared_norm(V.v[c][s]);
    if (!isfinite(d2) || !isfinite(v2)) {
      atomicOr(&V.monitor->flags, non_finite);
      V.monitor->particle = int(V.id[s]);
      d2 = v2 = 0;
    }
  }
  const double block_d2 = Reduce(storage).Reduce(d2, MaxOp{});
  __syncthreads();
  const double block_v2 = Reduce(storage).Reduce(v2, MaxOp{});
  if (threadIdx.x == 0) {
    atomic_max_bits(&V.monitor->max_displacement2, block_d2);
    atomic_max_bits(&V.monitor->max_speed2, block_v2);
  }
}

// The motion part alone (Eq. 2.11–2.12 with the stored forces, no torque), on scratch buffers.
template <int Dim>
__global__ void motion_only(const DeviceView<Dim>* view, int c) {
  const DeviceView<Dim>& V = *view;
  const uint32_t s = blockIdx.x * blockDim.x + threadIdx.x;
  if (s >= V.n) return;
  Vec<Dim> x = V.x[c][s], v = V.v[c][s];
  Angular<Dim> w = V.w[c][s];
  V.integrator.template update<Dim>(V.mass[s], V.inertia[s], V.force[s], zero_angular<Dim>(), x, v, w);
  V.x[1 - c][s] = x;
  V.v[1 - c][s] = v;
  V.w[1 - c][s] = w;
}

// ---- diagnostics: energies and contact counts (the modern form of Fig. 2.7) -------------

struct Sums {
  double e[4];        // translational, rotational, elastic, gravitational
  double contacts[2]; // pair contacts, wall contacts
};
struct AddSums {
  __device__ Sums operator()(const Sums& a, const Sums& b) const {
    Sums r;
    for (int k = 0; k < 4; ++k) r.e[k] = a.e[k] + b.e[k];
    for (int k = 0; k < 2; ++k) r.contacts[k] = a.contacts[k] + b.contacts[k];
    return r;
  }
};

// Per-block partial sums (CUB block reduction in shared memory, warp shuffles inside); the
// partials are then summed by one block in a fixed order, so the result is deterministic.
template <int Dim, class Model>
__global__ void __launch_bounds__(kBlock) diagnostics(const DeviceView<Dim>* view, Model law, int c,
                                                      Sums* partial) {
  using Reduce = cub::BlockReduce<Sums, kBlock>;
  __shared__ typename Reduce::TempStorage storage;
  const DeviceView<Dim>& V = *view;
  const uint32_t s = blockIdx.x * blockDim.x + threadIdx.x;
  Sums mine{};
  if (s < V.n) {
    dem::DemEnergy e;
    const Vec<Dim> xs = V.x[c][s];
    dem::add_body_energy<Dim>(V.mass[s], V.inertia[s], xs, V.v[c][s], V.w[c][s], V.gravity, e);
    const uint32_t p = V.id[s], ms = uint32_t(V.material[s]);
    for (uint32_t k = V.start[s]; k < V.start[s + 1]; ++k) {  // each pair once, from its first
      const uint32_t o = V.partner[k];
      if (V.id[o] < p) continue;
      const double overlap = V.radius[s] + V.radius[o] - norm(V.x[c][o] - xs);
      if (overlap <= 0) continue;
      const dem::ContactPair pair{V.pair_material[ms * V.materials + uint32_t(V.material[o])],
                                  dem::effective(V.radius[s], V.radius[o]),
                                  dem::effective(V.mass[s], V.mass[o])};
      e.elastic += law.normal_energy(pair, overlap);
    }
    const double t = V.time[c];
    for (int j = 0; j < kMaxWallSlots; ++j) {
      const int32_t w = V.wall_slot[size_t(s) * kMaxWallSlots + j];
      if (w < 0) break;
      Vec<Dim> normal;
      const double gap = V.wall[w].present(t) ? V.wall[w].gap(xs, V.radius[s], t, normal) : 1.0;
      if (gap >= 0) continue;
      const dem::ContactPair pair{V.pair_material[ms * V.materials + uint32_t(V.wall[w].material)],
                                  V.radius[s], V.mass[s]};
      e.elastic += law.normal_energy(pair, -gap);
    }
    mine.e[0] = e.translational;
    mine.e[1] = e.rotational;
    mine.e[2] = e.elastic;
    mine.e[3] = e.gravitational;
    mine.contacts[0] = double(V.contacts[s] & 0xffffu);
    mine.contacts[1] = double(V.contacts[s] >> 16);
  }
  const Sums block = Reduce(storage).Reduce(mine, AddSums{});
  if (threadIdx.x == 0) partial[blockIdx.x] = block;
}

__global__ void __launch_bounds__(kBlock) sum_partials(const Sums* partial, uint32_t count, Sums* total) {
  using Reduce = cub::BlockReduce<Sums, kBlock>;
  __shared__ typename Reduce::TempStorage storage;
  Sums mine{};
  for (uint32_t k = threadIdx.x; k < count; k += kBlock) mine = AddSums{}(mine, partial[k]);
  const Sums all = Reduce(storage).Reduce(mine, AddSums{});
  if (threadIdx.x == 0) *total = all;
}

uint32_t blocks(uint32_t n, int block = kBlock) { return (n + block - 1) / block; }

}  // namespace

// ---- the host side ----------------------------------------------------------------------

std::string gpu_unavailable_reason() {
  int count = 0;
  const cudaError_t e = cudaGetDeviceCount(&count);
  if (e != cudaSuccess) return format("no CUDA device found ({})", cudaGetErrorString(e));
  if (count == 0) return "no CUDA device found";
  return "";
}

void require_gpu() {
  const std::string why = gpu_unavailable_reason();
  if (!why.empty()) throw InputError("--sim", "gpu", "cpu or cpu-mt here: " + why);
}

template <int Dim>
struct GpuDem<Dim>::Impl {
  static constexpr int dim = Dim;
  using VecD = Vec<Dim>;
  using AngD = Angular<Dim>;

  dem::AnyContactModel model;
  dem::DemSettings<Dim> settings;
  std::vector<dem::Wall<Dim>> walls;
  uint32_t n = 0;
  int cur = 0;           // state buffer holding the current step
  double time = 0;       // host mirror of the device time (same additions)
  long long step = 0;
  long long rebuilds = 0;
  long long batch = 1;   // steps until the next read-back of the rebuild test
  bool rebuild_due = true;
  std::vector<VecD> wall_reference;  // wall displacements at the last rebuild
  VecD domain_hi;

  cudaStream_t stream = nullptr;
  DeviceView<Dim> view;      // host copy of *d_view
  Buffer<DeviceView<Dim>> d_view;
  Buffer<uint32_t> id, id_prev, position_prev;
  Buffer<VecD> x[2], v[2], scratch_vec, external_force, force, reference;
  Buffer<AngD> w[2], scratch_ang;
  Buffer<double> radius, mass, inertia, scratch_double;
  Buffer<int32_t> material, scratch_int, wall_slot, scratch_slot;
  Buffer<uint32_t> start, partner, start_prev, partner_prev, count, contacts;
  Buffer<StoredHistory<Dim>> history, history_prev, wall_history, scratch_wall_history;
  Buffer<uint32_t> owner;
  // The storage behind ResultSlots: the record in 3D, force and lever arrays in 2D.
  struct ResultBuffers {
    Buffer<EntryResult<3>> record;
    Buffer<VecD> force;
    Buffer<AngD> arm;
    void reserve(size_t count) {
      if constexpr (Dim == 3) {
        record.reserve(count);
      } else {
        force.reserve(count);
        arm.reserve(count);
      }
    }
    ResultSlots<Dim> slots() {
      if constexpr (Dim == 3) {
        return {record.get()};
      } else {
        return {force.get(), arm.get()};
      }
    }
    size_t bytes() const { return record.bytes() + force.bytes() + arm.bytes(); }
  };
  ResultBuffers pair_result, wall_result;
  Buffer<unsigned long long> touching;
  Buffer<uint8_t> wall_touching;
  // The work lists of contact_forces and the counts and scans that place them.
  Buffer<uint32_t> owned_count, pair_start, wall_count, wall_start, wall_entry;
  Buffer<PairItem> pair_item;
  Buffer<uint8_t> pair_has_history;
  Buffer<PairMaterial> pair_material;
  Buffer<WallGeometry<Dim>> wall;
  Buffer<double> time_buffer;
  Buffer<uint32_t> keys, keys_sorted, order_in, order;
  Buffer<uint32_t> cell_start, cell_end;
  Buffer<unsigned char> cub_temp;
  Buffer<Monitor> monitor;
  Monitor* monitor_host = nullptr;  // pinned
  // Totals of the three scans of a rebuild (the last elements of start, pair_start, wall_start)
  // and the longest list (it sets the words of the touching masks).
  struct ListTotals {
    uint32_t entries, owned_pairs, listed_walls, longest_list;
  };
  Buffer<uint32_t> longest_list;
  ListTotals* totals_host = nullptr;  // pinned
  Buffer<Sums> partial, total;
  uint32_t cell_count = 0;
  int key_bits = 1;
  bool first_rebuild = true;  // the uploaded lists are already in the *_prev buffers
  double last_speed = -1;  // largest speed of the last batch, < 0 before the first
  std::map<std::pair<int, int>, cudaGraphExec_t> graphs;  // (log2 steps, parity)
  // Device time of the rebuilds (events around each; read at the next synchronization).
  cudaEvent_t rebuild_began = nullptr, rebuild_ended = nullptr;
  bool rebuild_timing_pending = false;
  double rebuild_seconds = 0;

  explicit Impl(const dem::DemSystem<Dim>& s) : model(s.model), settings(s.settings), walls(s.walls) {
    require_gpu();
    PFDEM_CUDA(cudaStreamCreateWithFlags(&stream, cudaStreamNonBlocking));
    PFDEM_CUDA(cudaEventCreate(&rebuild_began));
    PFDEM_CUDA(cudaEventCreate(&rebuild_ended));
    PFDEM_CUDA(cudaMallocHost(&monitor_host, sizeof(Monitor)));
    PFDEM_CUDA(cudaMallocHost(&totals_host, sizeof(ListTotals)));
    const auto& P = s.particles;
    n = uint32_t(P.size());
    if (n == 0) throw RuntimeFailure("GpuDem: the system has no particles");
    time = s.time_s;
    step = s.step;
    domain_hi = settings.domain_hi;
    const size_t nm = s.material_count();
    if (s.pair_materials().size() != nm * nm || s.neighbors().start.size() != n + 1)
      throw RuntimeFailure("GpuDem: the DemSystem must be initialized before it is uploaded");

    // Particles in id order; the first rebuild sorts them by cell.
    std::vector<uint32_t> ids(n);
    std::iota(ids.begin(), ids.end(), 0u);
    id_prev.upload(ids);
    id.upload(ids);
    x[0].upload(P.position);
    v[0].upload(P.velocity);
    w[0].upload(P.angular_velocity);
    x[1].reserve(n);
    v[1].reserve(n);
    w[1].reserve(n);
    radius.upload(P.radius);
    mass.upload(P.mass);
    inertia.upload(P.inertia);
    material.upload(P.material);
    external_force.upload(P.external_force);
    force.upload(P.force);
    reference.reserve(n);
    contacts.upload(std::vector<uint32_t>(n, 0));
    pair_material.upload(s.pair_materials());
    std::vector<WallGeometry<Dim>> geometry(walls.begin(), walls.end());
    wall.upload(geometry);
    time_buffer.upload({time, time});
    upload_contacts(s);
    cell_grid(s);
    monitor.upload({Monitor{}});
    partial.reserve(blocks(n));
    total.reserve(1);
    scratch_double.reserve(n);
    scratch_vec.reserve(n);
    scratch_ang.reserve(n);
    scratch_int.reserve(n);
    count.reserve(n + 1);
    owned_count.reserve(n + 1);
    wall_count.reserve(n + 1);
    pair_start.reserve(n + 1);
    wall_start.reserve(n + 1);
    const size_t slots = size_t(n) * kMaxWallSlots;
    wall_entry.reserve(slots);
    wall_result.reserve(slots);
    wall_touching.reserve(slots);
    position_prev.reserve(n);
    keys.reserve(n);
    keys_sorted.reserve(n);
    order_in.reserve(n);
    order.reserve(n);
    longest_list.reserve(1);
    size_t sort_bytes = 0, scan_bytes = 0, max_bytes = 0;
    PFDEM_CUDA(cub::DeviceRadixSort::SortPairs(nullptr, sort_bytes, keys.get(), keys_sorted.get(),
                                               order_in.get(), order.get(), int(n), 0, key_bits));
    PFDEM_CUDA(cub::DeviceScan::ExclusiveSum(nullptr, scan_bytes, count.get(), start.get(), int(n + 1)));
    PFDEM_CUDA(cub::DeviceReduce::Max(nullptr, max_bytes, count.get(), longest_list.get(), int(n)));
    cub_temp.reserve(std::max<size_t>({sort_bytes, scan_bytes, max_bytes, 1}));

    view.n = n;
    view.materials = uint32_t(nm);
    view.walls = uint32_t(walls.size());
    view.gravity = settings.gravity;
    view.tolerance = settings.tolerance_m;
    view.integrator = dem::CentralDifference::with_damping(settings.time_step_s, settings.damping_rate_1_s);
    d_view.reserve(1);
    rebuild();  // also sizes contact_grid for the first lists
    collect_rebuild_time();
    rebuild_seconds = 0;  // the upload's rebuild is not the run's
    // Capture every graph now, so that timed runs (Tables 2.3–2.6) do not include the capture.
    for (int k = 0; k <= kMaxGraphLog; ++k)
      for (int parity = 0; parity < 2; ++parity) graph(k, parity);
  }

  ~Impl() {
    drop_graphs();
    cudaEventDestroy(rebuild_began);
    cudaEventDestroy(rebuild_ended);
    cudaFreeHost(totals_host);
    cudaFreeHost(monitor_host);
    cudaStreamDestroy(stream);
  }

  // The CPU's lists as the "previous" full lists of the first rebuild (identity order), so the
  // histories of a running state carry over; histories are stored from the lower id's side on
  // both partners, as DemSystem stores them for the pair.
  void upload_contacts(const dem::DemSystem<Dim>& s) {
    const auto& L = s.neighbors();
    std::vector<std::vector<std::pair<uint32_t, ContactHistory<Dim>>>> full(n);
    for (uint32_t i = 0; i < n; ++i)
      for (uint32_t k = L.start[i]; k < L.start[i + 1]; ++k) {
        full[i].push_back({L.partner[k], L.history[k]});
        full[L.partner[k]].push_back({i, L.history[k]});
      }
    std::vector<uint32_t> starts(n + 1, 0), partners;
    std::vector<StoredHistory<Dim>> histories;
    for (uint32_t i = 0; i < n; ++i) {
      std::sort(full[i].begin(), full[i].end(), [&](const auto& a, const auto& b) {
        return list_key(i, a.first, n) < list_key(i, b.first, n);
      });
      for (const auto& [q, h] : full[i]) {
        partners.push_back(q);
        histories.push_back(h);
      }
      starts[i + 1] = uint32_t(partners.size());
    }
    start_prev.upload(starts);
    partner_prev.upload(partners);
    history_prev.upload(histories);
    start.reserve(n + 1);

    const auto& W = s.wall_contacts();
    std::vector<int32_t> slots(size_t(n) * kMaxWallSlots, -1);
    std::vector<StoredHistory<Dim>> wall_h(size_t(n) * kMaxWallSlots);
    for (uint32_t i = 0; i < n && W.start.size() == n + 1; ++i) {
      if (W.start[i + 1] - W.start[i] > uint32_t(kMaxWallSlots))
        throw RuntimeFailure(format("particle {} has more than {} wall candidates", i, kMaxWallSlots));
      for (uint32_t k = W.start[i]; k < W.start[i + 1]; ++k) {
        slots[size_t(i) * kMaxWallSlots + (k - W.start[i])] = int32_t(W.wall[k]);
        wall_h[size_t(i) * kMaxWallSlots + (k - W.start[i])] = W.history[k];
      }
    }
    wall_slot.upload(slots);
    wall_history.upload(wall_h);
    scratch_slot.reserve(slots.size());
    scratch_wall_history.reserve(slots.size());
  }

  void cell_grid(const dem::DemSystem<Dim>& s) {
    double r_max = 0;
    for (double r : s.particles.radius) r_max = std::max(r_max, r);
    double size = 2 * (r_max + settings.tolerance_m);
    auto total = [&](double side) {
      double t = 1;
      for (int d = 0; d < Dim; ++d)
        t *= std::max(1.0, std::floor((settings.domain_hi[d] - settings.domain_lo[d]) / side));
      return t;
    };
    while (total(size) > double(1u << 26)) size *= 1.25;  // sparse systems in large domains
    cell_count = 1;
    for (int d = 0; d < Dim; ++d) {
      const double extent = settings.domain_hi[d] - settings.domain_lo[d];
      view.cells[d] = std::max(1, int(std::floor(extent / size)));
      view.cell_size[d] = extent / view.cells[d];
      cell_count *= uint32_t(view.cells[d]);
    }
    view.lo = settings.domain_lo;
    while ((1u << key_bits) < cell_count && key_bits < 31) ++key_bits;
    cell_start.reserve(cell_count);
    cell_end.reserve(cell_count);
  }

  void refresh_view() {
    view.id = id.get();
    for (int b = 0; b < 2; ++b) {
      view.x[b] = x[b].get();
      view.v[b] = v[b].get();
      view.w[b] = w[b].get();
    }
    view.radius = radius.get();
    view.mass = mass.get();
    view.inertia = inertia.get();
    view.material = material.get();
    view.external_force = external_force.get();
    view.force = force.get();
    view.reference = reference.get();
    view.start = start.get();
    view.partner = partner.get();
    view.history = history.get();
    view.owner = owner.get();
    view.pair_result = pair_result.slots();
    view.touching = touching.get();
    view.pair_start = pair_start.get();
    view.pair_item = pair_item.get();
    view.pair_has_history = pair_has_history.get();
    view.wall_entry = wall_entry.get();
    view.wall_slot = wall_slot.get();
    view.wall_history = wall_history.get();
    view.wall_result = wall_result.slots();
    view.wall_touching = wall_touching.get();
    view.contacts = contacts.get();
    view.pair_material = pair_material.get();
    view.wall = wall.get();
    view.time = time_buffer.get();
    view.cell_start = cell_start.get();
    view.cell_end = cell_end.get();
    view.monitor = monitor.get();
    PFDEM_CUDA(cudaMemcpyAsync(d_view.get(), &view, sizeof view, cudaMemcpyHostToDevice, stream));
  }

  template <class T>
  void reorder(Buffer<T>& data, Buffer<T>& scratch, int width = 1) {
    scratch.reserve(size_t(n) * width);
    gather<<<blocks(n), kBlock, 0, stream>>>(data.get(), scratch.get(), order.get(), n, width);
    data.swap(scratch);
  }

  Monitor read_monitor() {
    PFDEM_CUDA(cudaMemcpyAsync(monitor_host, monitor.get(), sizeof(Monitor), cudaMemcpyDeviceToHost, stream));
    PFDEM_CUDA(cudaStreamSynchronize(stream));
    return *monitor_host;
  }

  void fail_on_flags(const Monitor& m) {
    if (m.flags & non_finite)
      throw RuntimeFailure(format("particle {} has a non-finite state by step {}, t = {} s (gpu)",
                                  m.particle, step, time));
    if (m.flags & out_of_domain)
      throw RuntimeFailure(format("particle {} left the domain by step {}, t = {} s (gpu)", m.particle,
                                  step, time));
    if (m.flags & asymmetric_list)
      throw RuntimeFailure(format("particle {}: its neighbour list and a partner's disagree (gpu)",
                                  m.particle));
    if (m.flags & wall_slots_full)
      throw RuntimeFailure(format("particle {} has more than {} wall candidates at step {} (gpu)",
                                  m.particle, kMaxWallSlots, step));
  }

  void collect_rebuild_time() {
    if (!rebuild_timing_pending) return;
    PFDEM_CUDA(cudaEventSynchronize(rebuild_ended));
    float ms = 0;
    PFDEM_CUDA(cudaEventElapsedTime(&ms, rebuild_began, rebuild_ended));
    rebuild_seconds += 1e-3 * ms;
    rebuild_timing_pending = false;
  }

  // Sort by cell, reorder, rebuild lists and wall slots (module doc).
  void rebuild() {
    collect_rebuild_time();
    PFDEM_CUDA(cudaEventRecord(rebuild_began, stream));
    refresh_view();
    cell_keys<Dim><<<blocks(n), kBlock, 0, stream>>>(d_view.get(), cur, domain_hi, keys.get(), order_in.get());
    size_t bytes = cub_temp.bytes();
    PFDEM_CUDA(cub::DeviceRadixSort::SortPairs(cub_temp.get(), bytes, keys.get(), keys_sorted.get(),
                                               order_in.get(), order.get(), int(n), 0, key_bits, stream));
    // The old lists stay in the old order; ids of that order and the position of each id in it.
    id_prev.swap(id);
    position_of_id<<<blocks(n), kBlock, 0, stream>>>(id_prev.get(), position_prev.get(), n);
    id.reserve(n);
    gather<<<blocks(n), kBlock, 0, stream>>>(id_prev.get(), id.get(), order.get(), n, 1);
    reorder(x[cur], scratch_vec);
    reorder(v[cur], scratch_vec);
    reorder(w[cur], scratch_ang);
    reorder(radius, scratch_double);
    reorder(mass, scratch_double);
    reorder(inertia, scratch_double);
    reorder(material, scratch_int);
    reorder(external_force, scratch_vec);
    reorder(force, scratch_vec);
    // The reordered wall slots become the old ones, read by count_neighbours.
    reorder(wall_slot, scratch_slot, kMaxWallSlots);
    reorder(wall_history, scratch_wall_history, kMaxWallSlots);
    wall_slot.swap(scratch_slot);
    wall_history.swap(scratch_wall_history);
    wall_slot.reserve(size_t(n) * kMaxWallSlots);
    wall_history.reserve(size_t(n) * kMaxWallSlots);
    if (!first_rebuild) {
      start_prev.swap(start);
      partner_prev.swap(partner);
      history_prev.swap(history);
    }
    first_rebuild = false;
    start.reserve(n + 1);
    PFDEM_CUDA(cudaMemsetAsync(cell_start.get(), 0xff, cell_count * sizeof(uint32_t), stream));
    cell_ranges<<<blocks(n), kBlock, 0, stream>>>(keys_sorted.get(), cell_start.get(), cell_end.get(), n);
    refresh_view();
    count_neighbours<Dim><<<blocks(n), kBlock, 0, stream>>>(
        d_view.get(), cur, count.get(), owned_count.get(), wall_count.get(), scratch_slot.get(),
        scratch_wall_history.get());
    // Exclusive scans of the three counts (a zero appended: the last element is the total),
    // the totals copied back for the one synchronization of the rebuild.
    auto scan = [&](Buffer<uint32_t>& counts, Buffer<uint32_t>& starts, uint32_t* total) {
      PFDEM_CUDA(cudaMemsetAsync(counts.get() + n, 0, sizeof(uint32_t), stream));
      size_t scan_bytes = cub_temp.bytes();
      PFDEM_CUDA(cub::DeviceScan::ExclusiveSum(cub_temp.get(), scan_bytes, counts.get(), starts.get(),
                                               int(n + 1), stream));
      PFDEM_CUDA(cudaMemcpyAsync(total, starts.get() + n, sizeof *total, cudaMemcpyDeviceToHost, stream));
    };
    scan(count, start, &totals_host->entries);
    scan(owned_count, pair_start, &totals_host->owned_pairs);
    scan(wall_count, wall_start, &totals_host->listed_walls);
    size_t max_bytes = cub_temp.bytes();
    PFDEM_CUDA(cub::DeviceReduce::Max(cub_temp.get(), max_bytes, count.get(), longest_list.get(), int(n), stream));
    PFDEM_CUDA(cudaMemcpyAsync(&totals_host->longest_list, longest_list.get(), sizeof(uint32_t),
                               cudaMemcpyDeviceToHost, stream));
    const Monitor m = read_monitor();  // synchronizes
    fail_on_flags(m);
    const ListTotals totals = *totals_host;
    const uint32_t entries = totals.entries;
    partner.reserve(entries);
    history.reserve(entries);
    owner.reserve(entries);
    pair_result.reserve(entries);
    view.touching_words = TouchingMask::words_for(totals.longest_list);
    touching.reserve(size_t(n) * view.touching_words);
    pair_item.reserve(totals.owned_pairs);
    pair_has_history.reserve(totals.owned_pairs);
    refresh_view();
    fill_neighbours<Dim><<<blocks(n), kBlock, 0, stream>>>(
        d_view.get(), cur, position_prev.get(), start_prev.get(), partner_prev.get(), id_prev.get(),
        history_prev.get(), wall_start.get());
    if (entries > 0) pair_items<Dim><<<blocks(entries), kBlock, 0, stream>>>(d_view.get(), entries);
    set_reference<Dim><<<blocks(n), kBlock, 0, stream>>>(d_view.get(), cur);
    // The slots were rebuilt: clear their flags, so that empty slots read "not touching". The
    // masks were cleared by the last gather, but their layout may have changed.
    PFDEM_CUDA(cudaMemsetAsync(wall_touching.get(), 0, size_t(n) * kMaxWallSlots, stream));
    PFDEM_CUDA(cudaMemsetAsync(touching.get(), 0,
                               size_t(n) * view.touching_words * sizeof(unsigned long long), stream));
    PFDEM_CUDA(cudaMemsetAsync(&monitor.get()->max_displacement2, 0, sizeof(unsigned long long), stream));
    PFDEM_CUDA(cudaGetLastError());
    wall_reference.resize(walls.size());
    for (size_t k = 0; k < walls.size(); ++k) wall_reference[k] = walls[k].displacement(time);
    view.owned_pairs = totals.owned_pairs;
    view.listed_walls = totals.listed_walls;
    refresh_view();
    ++rebuilds;
    rebuild_due = false;
    // The graphs launch contact_forces with the grid of their capture: a thread per item and as
    // many again, room for the bed to compact. Lists that outgrow one thread per item would make
    // every thread stride twice or more (the loose start of a die fill sized the grid: its dense
    // flow then ran at 5e4 instead of 7.5e4 steps/s on an H200, docs/benchmarks.md 2026-12-20),
    // so the grid is made twice the items again and the graphs are captured anew as they are
    // next launched. No result depends on the grid.
    const uint32_t items = view.owned_pairs + view.listed_walls;
    if (blocks(items + 1) > contact_grid) {
      contact_grid = blocks(2 * items + 1);
      drop_graphs();
    }
    PFDEM_CUDA(cudaEventRecord(rebuild_ended, stream));
    rebuild_timing_pending = true;
  }
  uint32_t contact_grid = 1;  // blocks of contact_forces in the graphs

  void drop_graphs() {
    for (auto& [key, exec] : graphs) cudaGraphExecDestroy(exec);  // in flight: freed when done
    graphs.clear();
  }

  bool wall_moved(double t) const {
    const double xres2 = settings.rebuild_distance_m * settings.rebuild_distance_m;
    for (size_t k = 0; k < walls.size(); ++k)
      if (squared_norm(walls[k].displacement(t) - wall_reference[k]) > xres2) return true;
    return false;
  }

  // A launch into the captured stream as a programmatic dependent of the kernel before it.
  template <class... Params, class... Args>
  void launch_dependent(void (*kernel)(Params...), uint32_t grid, uint32_t block, Args&&... args) {
    cudaLaunchAttribute attribute{};
    attribute.id = cudaLaunchAttributeProgrammaticStreamSerialization;
    attribute.val.programmaticStreamSerializationAllowed = 1;
    cudaLaunchConfig_t config{};
    config.gridDim = dim3(grid);
    config.blockDim = dim3(block);
    config.stream = stream;
    config.attrs = &attribute;
    config.numAttrs = 1;
    PFDEM_CUDA(cudaLaunchKernelEx(&config, kernel, std::forward<Args>(args)...));
  }

  cudaGraphExec_t graph(int log_steps, int parity) {
    auto& exec = graphs[{log_steps, parity}];
    if (exec) return exec;
    cudaGraph_t g;
    PFDEM_CUDA(cudaStreamBeginCapture(stream, cudaStreamCaptureModeThreadLocal));
    std::visit(
        [&](const auto& law) {
          int c = parity;
          for (long long k = 0; k < (1ll << log_steps); ++k, c = 1 - c) {
            launch_dependent(contact_forces<Dim, std::decay_t<decltype(law)>>, contact_grid, kBlock,
                             d_view.get(), law, c);
            launch_dependent(gather_and_integrate<Dim>, blocks(n, kGatherBlock), kGatherBlock,
                             d_view.get(), c);
          }
        },
        model);
    PFDEM_CUDA(cudaStreamEndCapture(stream, &g));
    PFDEM_CUDA(cudaGraphInstantiate(&exec, g, 0));
    PFDEM_CUDA(cudaGraphDestroy(g));
    return exec;
  }

  // Runs `steps` steps as graphs of 2^k steps (binary decomposition of the count).
  void run_steps(long long steps) {
    for (int k = kMaxGraphLog; k >= 0; --k) {
      while (steps >= (1ll << k)) {
        PFDEM_CUDA(cudaGraphLaunch(graph(k, cur), stream));
        if (k == 0) cur = 1 - cur;
        steps -= 1ll << k;
      }
    }
  }

  void advance(long long steps) {
    const double dt = settings.time_step_s;
    const double xres = settings.rebuild_distance_m;
    while (steps > 0) {
      if (rebuild_due) {
        rebuild();
        batch = safe_batch(0, last_speed);
      }
      // Steps before a moving wall has moved more than XRES (DemSystem checks before each step).
      const long long limit = std::min(steps, batch);
      long long b = 0;
      double t = time;
      while (b < limit && !wall_moved(t)) {
        t += dt;
        ++b;
      }
      if (b == 0) {
        rebuild_due = true;
        continue;
      }
      run_steps(b);
      time = t;
      step += b;
      steps -= b;
      check_state<Dim><<<blocks(n), kBlock, 0, stream>>>(d_view.get(), cur);
      Monitor m = read_monitor();
      collect_rebuild_time();
      fail_on_flags(m);
      const double d = std::sqrt(std::bit_cast<double>(m.max_displacement2));
      last_speed = std::sqrt(std::bit_cast<double>(m.max_speed2));
      const double overlap = std::bit_cast<double>(m.max_overlap_ratio);
      max_overlap_seen = std::max(max_overlap_seen, overlap);
      if (overlap > settings.max_overlap_fraction)
        throw RuntimeFailure(format(
            "overlap reached {} of a radius (limit {}) by step {}, t = {} s (gpu): the time step "
            "is too large, the material too soft, or a particle is wedged (between a moving wall "
            "and a fixed one or packed particles)", overlap, settings.max_overlap_fraction, step, time));
      rebuild_due = d > xres;
      batch = safe_batch(d, last_speed);
      // max_speed2 and max_overlap_ratio restart for the next batch (adjacent fields).
      PFDEM_CUDA(cudaMemsetAsync(&monitor.get()->max_speed2, 0, 2 * sizeof(unsigned long long), stream));
    }
  }

  // Steps that keep every particle within TOL of its rebuild position at twice the largest speed
  // of the last batch: the list (gap < 2 TOL at the rebuild) then still holds every contact.
  long long safe_batch(double displacement, double speed) const {
    if (speed < 0) return 1;  // not measured yet
    if (speed == 0) return kMaxBatch;
    const double room = settings.tolerance_m - displacement;
    return std::clamp<long long>((long long)(room / (2 * speed * settings.time_step_s)), 1, kMaxBatch);
  }
  double max_overlap_seen = 0;

  template <class T>
  std::vector<T> by_id(const Buffer<T>& data, const std::vector<uint32_t>& ids) const {
    const std::vector<T> sorted = data.download(n);
    std::vector<T> out(n);
    for (uint32_t s = 0; s < n; ++s) out[ids[s]] = sorted[s];
    return out;
  }
};

template <int Dim>
GpuDem<Dim>::GpuDem(const dem::DemSystem<Dim>& state) : impl_(std::make_unique<Impl>(state)) {}
template <int Dim>
GpuDem<Dim>::~GpuDem() = default;

template <int Dim>
void GpuDem<Dim>::set_damping(double rate_1_s) {
  auto& I = *impl_;
  if (rate_1_s == I.settings.damping_rate_1_s) return;
  I.settings.damping_rate_1_s = rate_1_s;
  I.view.integrator = dem::CentralDifference::with_damping(I.settings.time_step_s, rate_1_s);
  I.refresh_view();
}

template <int Dim>
void GpuDem<Dim>::advance(long long steps) {
  impl_->advance(steps);
}

template <int Dim>
void GpuDem<Dim>::download_particles(dem::DemSystem<Dim>& into) const {
  auto& I = *impl_;
  PFDEM_CUDA(cudaStreamSynchronize(I.stream));
  const std::vector<uint32_t> ids = I.id.download(I.n);
  auto& P = into.particles;
  P.position = I.by_id(I.x[I.cur], ids);
  P.velocity = I.by_id(I.v[I.cur], ids);
  P.angular_velocity = I.by_id(I.w[I.cur], ids);
  P.force = I.by_id(I.force, ids);
  into.time_s = I.time;
  into.step = I.step;
}

template <int Dim>
void GpuDem<Dim>::download_contacts(dem::DemSystem<Dim>& into) const {
  auto& I = *impl_;
  download_particles(into);
  const uint32_t n = I.n;
  const std::vector<uint32_t> ids = I.id.download(n);
  const std::vector<uint32_t> start = I.start.download(n + 1);
  const std::vector<uint32_t> partner = I.partner.download(start[n]);
  const std::vector<StoredHistory<Dim>> history = I.history.download(start[n]);
  // DemSystem's half list: partners j > i ascending, which is the head of each GPU list.
  std::vector<uint32_t> sorted_of_id(n);
  for (uint32_t s = 0; s < n; ++s) sorted_of_id[ids[s]] = s;
  dem::NeighborList<Dim> list;
  list.start.assign(n + 1, 0);
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t s = sorted_of_id[i];
    for (uint32_t e = start[s]; e < start[s + 1] && ids[partner[e]] > i; ++e) {
      list.partner.push_back(ids[partner[e]]);
      list.history.push_back(history[e]);
    }
    list.start[i + 1] = uint32_t(list.partner.size());
  }

  const std::vector<int32_t> slots = I.wall_slot.download(size_t(n) * kMaxWallSlots);
  const std::vector<StoredHistory<Dim>> wall_h = I.wall_history.download(size_t(n) * kMaxWallSlots);
  typename dem::DemSystem<Dim>::WallList walls;
  walls.start.assign(n + 1, 0);
  for (uint32_t i = 0; i < n; ++i) {
    const size_t base = size_t(sorted_of_id[i]) * kMaxWallSlots;
    for (int j = 0; j < kMaxWallSlots && slots[base + j] >= 0; ++j) {
      walls.wall.push_back(uint32_t(slots[base + j]));
      walls.history.push_back(wall_h[base + j]);
    }
    walls.start[i + 1] = uint32_t(walls.wall.size());
  }
  into.adopt_contacts(std::move(list), std::move(walls));
}

template <int Dim>
double GpuDem<Dim>::rebuild_seconds() {
  impl_->collect_rebuild_time();
  return impl_->rebuild_seconds;
}

template <int Dim>
double GpuDem<Dim>::time_s() const {
  return impl_->time;
}
template <int Dim>
long long GpuDem<Dim>::step() const {
  return impl_->step;
}

// Energies and contact counts of the current state: per-block partial sums, then one block.
template <class Impl>
Sums diagnostic_sums(Impl& I) {
  std::visit(
      [&](const auto& law) {
        diagnostics<Impl::dim><<<blocks(I.n), kBlock, 0, I.stream>>>(I.d_view.get(), law, I.cur,
                                                                     I.partial.get());
      },
      I.model);
  sum_partials<<<1, kBlock, 0, I.stream>>>(I.partial.get(), blocks(I.n), I.total.get());
  return I.total.download(1)[0];
}

template <int Dim>
dem::DemCounters GpuDem<Dim>::counters() {
  auto& I = *impl_;
  dem::DemCounters c;
  const Sums sums = diagnostic_sums(I);
  c.rebuilds = I.rebuilds;
  c.listed_pairs = I.view.owned_pairs;
  c.contacts = size_t(sums.contacts[0]);
  c.wall_contacts = size_t(sums.contacts[1]);
  c.max_overlap_ratio = I.max_overlap_seen;
  I.max_overlap_seen = 0;
  return c;
}

template <int Dim>
dem::DemEnergy GpuDem<Dim>::energy() const {
  const Sums sums = diagnostic_sums(*impl_);
  return {sums.e[0], sums.e[1], sums.e[2], sums.e[3]};
}

template <int Dim>
void GpuDem<Dim>::advance_profiled(long long steps) {
  auto& I = *impl_;
  PFDEM_CUDA(cudaStreamSynchronize(I.stream));
  I.rebuild_due = true;
  PFDEM_CUDA(cudaProfilerStart());
  advance(steps);
  PFDEM_CUDA(cudaStreamSynchronize(I.stream));
  PFDEM_CUDA(cudaProfilerStop());
}

template <int Dim>
double GpuDem<Dim>::time_motion(long long steps) const {
  auto& I = *impl_;
  // Scratch copies of the state in the view's buffers so the run's state is untouched.
  Buffer<Vec<Dim>> xs[2], vs[2];
  Buffer<Angular<Dim>> ws[2];
  for (int b = 0; b < 2; ++b) {
    xs[b].reserve(I.n);
    vs[b].reserve(I.n);
    ws[b].reserve(I.n);
  }
  PFDEM_CUDA(cudaMemcpyAsync(xs[0].get(), I.x[I.cur].get(), I.n * sizeof(Vec<Dim>), cudaMemcpyDeviceToDevice, I.stream));
  PFDEM_CUDA(cudaMemcpyAsync(vs[0].get(), I.v[I.cur].get(), I.n * sizeof(Vec<Dim>), cudaMemcpyDeviceToDevice, I.stream));
  PFDEM_CUDA(cudaMemcpyAsync(ws[0].get(), I.w[I.cur].get(), I.n * sizeof(Angular<Dim>), cudaMemcpyDeviceToDevice, I.stream));
  DeviceView<Dim> scratch = I.view;
  for (int b = 0; b < 2; ++b) {
    scratch.x[b] = xs[b].get();
    scratch.v[b] = vs[b].get();
    scratch.w[b] = ws[b].get();
  }
  Buffer<DeviceView<Dim>> d_scratch;
  d_scratch.upload({scratch});
  PFDEM_CUDA(cudaStreamSynchronize(I.stream));
  Stopwatch watch;
  for (long long k = 0; k < steps; ++k)
    motion_only<Dim><<<blocks(I.n), kBlock, 0, I.stream>>>(d_scratch.get(), int(k & 1));
  PFDEM_CUDA(cudaStreamSynchronize(I.stream));
  return watch.seconds();
}

template <int Dim>
size_t GpuDem<Dim>::device_bytes() const {
  const auto& I = *impl_;
  size_t bytes = 0;
  for (size_t b : {I.id.bytes(), I.id_prev.bytes(), I.position_prev.bytes(), I.x[0].bytes(), I.x[1].bytes(),
                   I.v[0].bytes(), I.v[1].bytes(), I.w[0].bytes(), I.w[1].bytes(), I.scratch_vec.bytes(),
                   I.scratch_ang.bytes(), I.external_force.bytes(), I.force.bytes(), I.reference.bytes(),
                   I.radius.bytes(), I.mass.bytes(), I.inertia.bytes(), I.scratch_double.bytes(),
                   I.material.bytes(), I.scratch_int.bytes(), I.wall_slot.bytes(), I.scratch_slot.bytes(),
                   I.start.bytes(), I.partner.bytes(), I.start_prev.bytes(), I.partner_prev.bytes(),
                   I.count.bytes(), I.contacts.bytes(), I.history.bytes(), I.history_prev.bytes(),
                   I.owner.bytes(), I.pair_result.bytes(), I.touching.bytes(), I.owned_count.bytes(),
                   I.pair_start.bytes(), I.pair_item.bytes(), I.pair_has_history.bytes(),
                   I.wall_count.bytes(), I.wall_start.bytes(), I.wall_entry.bytes(), I.wall_result.bytes(),
                   I.wall_touching.bytes(), I.wall_history.bytes(),
                   I.scratch_wall_history.bytes(), I.keys.bytes(),
                   I.keys_sorted.bytes(), I.order_in.bytes(), I.order.bytes(), I.cell_start.bytes(),
                   I.cell_end.bytes(), I.cub_temp.bytes(), I.partial.bytes()})
    bytes += b;
  return bytes;
}

template class GpuDem<2>;
template class GpuDem<3>;

}  // namespace pfdem::ch2
