#include "pfdem/dem/system.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <sstream>
#include <type_traits>
#include <utility>

#include "pfdem/core/errors.hpp"
#include "pfdem/core/log.hpp"
#include "pfdem/core/units.hpp"

namespace pfdem::dem {

namespace {
template <int Dim>
std::string describe(const Vec<Dim>& v) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << v[0];
  for (int d = 1; d < Dim; ++d) s << ", " << v[d];
  s << ")";
  return s.str();
}
}  // namespace

template <int Dim>
int DemSystem<Dim>::material_index(const std::string& name) const {
  for (size_t m = 0; m < materials.size(); ++m)
    if (materials[m].name == name) return int(m);
  std::string names;
  for (const auto& m : materials) names += (names.empty() ? "" : ", ") + m.name;
  throw InputError("material", name, "one of the defined materials: " + names);
}

template <int Dim>
double DemSystem<Dim>::rayleigh_time_step() const {
  double dt = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < particles.size(); ++i) {
    const Material& m = materials[size_t(particles.material[i])];
    dt = std::min(dt, units::rayleigh_time_step(particles.radius[i], particles.density[i],
                                                m.young_pa, m.poisson));
  }
  return dt;
}

template <int Dim>
void DemSystem<Dim>::initialize(ThreadPool& pool) {
  const size_t nm = materials.size();
  pair_material_.resize(nm * nm);
  for (size_t a = 0; a < nm; ++a)
    for (size_t b = 0; b < nm; ++b) pair_material_[a * nm + b] = combine(materials[a], materials[b]);

  const DemSettings<Dim>& s = settings;
  if (!(s.time_step_s > 0)) throw InputError("dem.time_step", std::to_string(s.time_step_s), "> 0 s");
  if (particles.size() > 0) {
    const double rayleigh = rayleigh_time_step();
    if (s.time_step_s > rayleigh)
      throw InputError("dem.time_step", format("{} s", s.time_step_s),
                       format("<= the Rayleigh step {} s (Eq. 2.13)", rayleigh));
  }
  if (!(s.tolerance_m > 0)) throw InputError("dem.tolerance", std::to_string(s.tolerance_m), "> 0 m");
  if (!(s.rebuild_distance_m > 0 && s.rebuild_distance_m <= s.tolerance_m))
    throw InputError("dem.rebuild_distance", format("{} m", s.rebuild_distance_m),
                     format("(0, TOL = {} m]: XRES > TOL could miss contacts", s.tolerance_m));
  double r_max = 0;
  for (size_t i = 0; i < particles.size(); ++i) {
    r_max = std::max(r_max, particles.radius[i]);
    for (int d = 0; d < Dim; ++d)
      if (!(particles.position[i][d] >= s.domain_lo[d] && particles.position[i][d] <= s.domain_hi[d]))
        throw InputError(format("particle {} position", particles.id[i]), describe<Dim>(particles.position[i]),
                         "inside the domain " + describe<Dim>(s.domain_lo) + " – " +
                             describe<Dim>(s.domain_hi));
  }
  const double box = s.box_size_m > 0 ? s.box_size_m : 2 * (r_max + s.tolerance_m);
  // At most ~8 boxes per particle: a sparse system in a large domain gets larger boxes.
  cells_.emplace(s.domain_lo, s.domain_hi, box, std::max<size_t>(8 * particles.size(), 4096));
  // A system restored from a checkpoint keeps its lists (bit-identical restart).
  if (reference_position_.size() != particles.size() || reference_wall_shift_.size() != walls.size())
    rebuild(pool);

  // Particles must not overlap each other at the start (DESIGN §4); a running state may.
  for (size_t i = 0; step == 0 && s.reject_initial_overlap && i < particles.size(); ++i) {
    for (uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k) {
      const uint32_t j = pairs_.partner[k];
      const double gap = norm(particles.position[j] - particles.position[i]) -
                         particles.radius[i] - particles.radius[j];
      if (gap < -1e-6 * particles.radius[i])
        throw InputError(format("particles {} and {}", particles.id[i], particles.id[j]),
                         format("overlap {} m at {} and {}", -gap, describe<Dim>(particles.position[i]),
                                describe<Dim>(particles.position[j])),
                         "no overlap at the start");
    }
  }
  thread_max_.assign(size_t(pool.size()), 0);
}

template <int Dim>
void DemSystem<Dim>::rebuild_wall_list() {
  WallList next;
  next.start.assign(particles.size() + 1, 0);
  const double reach = 2 * settings.tolerance_m;
  Vec<Dim> n;
  for (size_t i = 0; i < particles.size(); ++i) {
    for (size_t w = 0; w < walls.size(); ++w) {
      if (!walls[w].present(time_s)) continue;
      if (walls[w].gap(particles.position[i], particles.radius[i], time_s, n) < reach) {
        next.wall.push_back(uint32_t(w));
        ContactHistory<Dim> h{};
        for (uint32_t k = wall_list_.start.size() == particles.size() + 1 ? wall_list_.start[i] : 0;
             wall_list_.start.size() == particles.size() + 1 && k < wall_list_.start[i + 1]; ++k)
          if (wall_list_.wall[k] == w) h = wall_list_.history[k];
        next.history.push_back(h);
      }
    }
    next.start[i + 1] = uint32_t(next.wall.size());
  }
  wall_list_ = std::move(next);
}

template <int Dim>
void DemSystem<Dim>::sort_particles() {
  const size_t n = particles.size();
  double r_max = 0;
  for (double r : particles.radius) r_max = std::max(r_max, r);
  const std::vector<uint32_t> order =
      spatial_order<Dim>(particles.position, settings.domain_lo, 2 * r_max);
  std::vector<uint32_t> new_index(n);
  for (size_t i = 0; i < n; ++i) new_index[order[i]] = uint32_t(i);

  // The histories of the touching pairs under the new numbers, each pair listed by its lower
  // index as the half list wants (mirrored when that swaps its bodies); the rebuild that follows
  // carries them into the new list as it carries any listed pair's.
  struct Carried {
    uint32_t owner, partner;
    ContactHistory<Dim> history;
  };
  std::vector<Carried> carried;
  for (size_t i = 0; pairs_.start.size() == n + 1 && i < n; ++i)
    for (uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k) {
      if (!pairs_.history[k].active()) continue;
      const uint32_t a = new_index[i], b = new_index[pairs_.partner[k]];
      carried.push_back(a < b ? Carried{a, b, pairs_.history[k]}
                              : Carried{b, a, pairs_.history[k].mirrored()});
    }
  std::sort(carried.begin(), carried.end(), [](const Carried& x, const Carried& y) {
    return std::pair(x.owner, x.partner) < std::pair(y.owner, y.partner);
  });
  NeighborList<Dim> renumbered;
  renumbered.start.assign(n + 1, 0);
  for (const Carried& c : carried) {
    ++renumbered.start[c.owner + 1];
    renumbered.partner.push_back(c.partner);
    renumbered.history.push_back(c.history);
  }
  for (size_t i = 0; i < n; ++i) renumbered.start[i + 1] += renumbered.start[i];
  pairs_ = std::move(renumbered);

  // Wall candidates and their histories move with their particle.
  if (wall_list_.start.size() == n + 1) {
    WallList moved;
    moved.start.assign(n + 1, 0);
    for (size_t i = 0; i < n; ++i) {
      for (uint32_t k = wall_list_.start[order[i]]; k < wall_list_.start[order[i] + 1]; ++k) {
        moved.wall.push_back(wall_list_.wall[k]);
        moved.history.push_back(wall_list_.history[k]);
      }
      moved.start[i + 1] = uint32_t(moved.wall.size());
    }
    wall_list_ = std::move(moved);
  }
  particles.permute(order);
}

template <int Dim>
void DemSystem<Dim>::rebuild(ThreadPool& pool) {
  ScopedTimer timer(timers, "search");
  if (settings.sort_at_rebuild) sort_particles();
  cells_->rebuild(particles.position, particles.radius, settings.tolerance_m, pairs_, pool);
  rebuild_wall_list();
  reference_position_ = particles.position;
  reference_wall_shift_.resize(walls.size());
  for (size_t w = 0; w < walls.size(); ++w) reference_wall_shift_[w] = walls[w].displacement(time_s);
  max_displacement2_ = 0;
  mark_touching();
  ++counters_.rebuilds;
  counters_.listed_pairs = pairs_.pairs();
}

// After the lists change: a pair with an active history was touching.
template <int Dim>
void DemSystem<Dim>::mark_touching() {
  const size_t pairs = pairs_.pairs();
  touched_.resize(pairs);
  for (size_t k = 0; k < pairs; ++k) touched_[k] = pairs_.history[k].active();
  touching_.resize(pairs);
  ended_.resize(pairs);
  contact_force_.resize(pairs);
  contact_arm_.resize(pairs);
}

template <int Dim>
void DemSystem<Dim>::adopt_contacts(NeighborList<Dim> pairs, WallList wall_list) {
  pairs_ = std::move(pairs);
  wall_list_ = std::move(wall_list);
  reference_position_ = particles.position;
  reference_wall_shift_.resize(walls.size());
  for (size_t w = 0; w < walls.size(); ++w) reference_wall_shift_[w] = walls[w].displacement(time_s);
  max_displacement2_ = std::numeric_limits<double>::infinity();
  mark_touching();
  counters_.listed_pairs = pairs_.pairs();
}

template <int Dim>
bool DemSystem<Dim>::needs_rebuild() const {
  const double xres2 = settings.rebuild_distance_m * settings.rebuild_distance_m;
  if (max_displacement2_ > xres2) return true;
  for (size_t w = 0; w < walls.size(); ++w) {
    if (squared_norm(walls[w].displacement(time_s) - reference_wall_shift_[w]) > xres2) return true;
  }
  return false;
}

template <int Dim>
template <class Model>
void DemSystem<Dim>::step_with(const Model& law, ThreadPool& pool) {
  const size_t n = particles.size();
  const double dt = settings.time_step_s;
  const size_t nm = materials.size();
  wall_force_.resize(n);
  wall_torque_.resize(n);
  own_first_.resize(n);
  own_end_.resize(n);
  const int threads = pool.size();
  thread_contacts_.assign(size_t(threads), 0);
  thread_first_.assign(size_t(threads), 0);
  thread_particle_contacts_.resize(size_t(threads));
  // A chunk that step 1 does not run (fewer particles than threads) stays empty.
  thread_begin_.assign(size_t(threads) + 1, uint32_t(n));
  thread_partners_lo_.assign(size_t(threads), 0);
  thread_partners_hi_.assign(size_t(threads), 0);
  thread_incoming_.assign(size_t(threads) + 1, 0);
  incoming_start_.resize(n + 1);
  thread_wall_contacts_.assign(size_t(threads), 0);
  thread_overlap_.assign(size_t(threads), 0);
  thread_bad_.assign(size_t(threads), -1);
  thread_worst_.assign(size_t(threads), 0);
  auto& P = particles;

  // 1. Pair forces (stored per pair) and wall forces (per particle). The threads split the
  // particles by work, modelled as a particle costing about a quarter of a listed pair (in the
  // half list the low indices hold most pairs when the particles are not in spatial order) and
  // corrected by the time each chunk took (AdaptiveSplit): where the touching pairs and wall
  // contacts crowd into one chunk, as in a shoe full of discs above a die filling from below,
  // the listed pairs alone split 60 : 40 or worse in time. No result depends on the split.
  Stopwatch watch;
  const auto work = [&](size_t i) { return i + 4 * size_t(pairs_.start[i]); };
  pool.parallel_for_adaptive(n, work, contact_split_, [&](size_t begin, size_t end, int t) {
    // Which listed pairs touch: a distance test that reads only positions and radii. The chunk's
    // touching pairs get the slots from its first pair index on (a chunk has no more contacts
    // than listed pairs, so chunks never share a slot), written without a jump: in a bed about
    // a fifth of the listed pairs touch, in no pattern a branch predictor could learn.
    const uint32_t first = pairs_.start[begin];
    TouchingPair* touch = touching_.data() + first;
    uint32_t* ended = ended_.data() + first;  // pairs that separated: their histories end
    size_t count = 0, ends = 0;
    // Raw pointers in locals: a store through the byte flags may alias anything, so with the
    // vectors' members the compiler reloads every array's address after each store.
    const Vec<Dim>* x = P.position.data();
    const double* radius = P.radius.data();
    const uint32_t* start = pairs_.start.data();
    const uint32_t* partner = pairs_.partner.data();
    uint8_t* touched = touched_.data();
    for (size_t i = begin; i < end; ++i) {
      const Vec<Dim> xi = x[i];
      const double ri = radius[i];
      own_first_[i] = first + uint32_t(count);
      const uint32_t k_end = start[i + 1];  // a local: the stores below could alias start[]
      for (uint32_t k = start[i]; k < k_end; ++k) {
        const uint32_t j = partner[k];
        const double dist2 = squared_norm(Vec<Dim>(x[j] - xi));
        const bool now = !particles_apart(dist2, ri, radius[j]);
        const bool separated = !now & bool(touched[k]);  // & not &&: no jump
        touched[k] = now;
        touch[count] = TouchingPair{k, uint32_t(i), j, dist2};
        count += now;
        ended[ends] = k;
        ends += separated;
      }
      own_end_[i] = first + uint32_t(count);
    }
    for (size_t e = 0; e < ends; ++e) pairs_.history[ended[e]] = ContactHistory<Dim>{};
    double worst = 0;
    size_t worst_particle = 0;
    touching_pair_forces(law, first, count, worst, worst_particle);
    size_t wall_contacts = 0;
    ContactResult<Dim> r;
    for (size_t i = begin; i < end; ++i) {
      const double ri = P.radius[i];
      const size_t mi = size_t(P.material[i]);
      const BodyState<Dim> bi{P.position[i], P.velocity[i], P.angular_velocity[i], ri, P.mass[i]};
      Vec<Dim> fw = Vec<Dim>::Zero();
      Angular<Dim> tw = zero_angular<Dim>();
      for (uint32_t k = wall_list_.start[i]; k < wall_list_.start[i + 1]; ++k) {
        const Wall<Dim>& wall = walls[wall_list_.wall[k]];
        if (!wall_contact(law, pair_material_[mi * nm + size_t(wall.material)], wall, time_s, bi, dt,
                          wall_list_.history[k], r))
          continue;
        if (r.overlap / ri > worst) {
          worst = r.overlap / ri;
          worst_particle = i;
        }
        fw += r.force_on_1;
        tw += ri * r.arm;
        ++wall_contacts;
      }
      wall_force_[i] = fw;
      wall_torque_[i] = tw;
    }
    thread_first_[size_t(t)] = first;
    thread_contacts_[size_t(t)] = count;
    thread_begin_[size_t(t)] = uint32_t(begin);
    // The chunk's partners per particle, counted (and zeroed) only over the range they fall in:
    // in spatial order that is the chunk and a little beyond, so the other thread, which reads
    // the counts of its own particles, does not pull this thread's whole array across.
    uint32_t lo = uint32_t(n), hi = 0;
    for (size_t e = 0; e < count; ++e) {
      const uint32_t j = touch[e].partner;
      lo = j < lo ? j : lo;
      hi = j >= hi ? j + 1 : hi;
    }
    auto& per_particle = thread_particle_contacts_[size_t(t)];
    per_particle.resize(n);
    if (lo < hi) std::fill(per_particle.begin() + lo, per_particle.begin() + hi, 0u);
    for (size_t e = 0; e < count; ++e) ++per_particle[touch[e].partner];
    thread_partners_lo_[size_t(t)] = lo;
    thread_partners_hi_[size_t(t)] = std::max(lo, hi);
    thread_wall_contacts_[size_t(t)] = wall_contacts;
    thread_overlap_[size_t(t)] = worst;
    thread_worst_[size_t(t)] = (long long)worst_particle;
  });

  // The pairs where each particle is the partner, in pair order: a counting sort of the threads'
  // lists (a few per particle, against the listed pairs a gather over the lists would visit).
  // Each thread turns the counts of its own chunk's particles into write positions, relative to
  // the chunk: thread 0's pairs of a particle first, and the threads' lists are in pair order;
  // the chunks' totals, summed, place the chunks; then each thread files its own pairs. (A serial
  // pass over all particles was a sixth of a two-thread die2d_6000 step, waiting on the cache
  // lines the other core had written.)
  const auto& partners_lo = thread_partners_lo_;
  const auto& partners_hi = thread_partners_hi_;
  pool.run([&](int t) {
    uint32_t sum = 0;
    for (uint32_t i = thread_begin_[size_t(t)]; i < thread_begin_[size_t(t) + 1]; ++i) {
      incoming_start_[i] = sum;  // relative to the chunk until its place is known
      for (int u = 0; u < threads; ++u)
        if (i >= partners_lo[size_t(u)] && i < partners_hi[size_t(u)])
          sum += std::exchange(thread_particle_contacts_[size_t(u)][i], sum);
    }
    thread_incoming_[size_t(t) + 1] = sum;
  });
  for (int t = 0; t < threads; ++t) thread_incoming_[size_t(t) + 1] += thread_incoming_[size_t(t)];
  incoming_start_[n] = thread_incoming_[size_t(threads)];
  incoming_slot_.resize(incoming_start_[n]);
  pool.run([&](int t) {
    for (uint32_t i = thread_begin_[size_t(t)]; i < thread_begin_[size_t(t) + 1]; ++i)
      incoming_start_[i] += thread_incoming_[size_t(t)];
    auto& next = thread_particle_contacts_[size_t(t)];
    const uint32_t first = thread_first_[size_t(t)];
    const TouchingPair* touch = touching_.data() + first;
    for (uint32_t e = 0; e < thread_contacts_[size_t(t)]; ++e) {
      const uint32_t j = touch[e].partner;
      // The chunk holding j: this one or a later one (partners follow their owners).
      size_t chunk = j >= thread_begin_[size_t(t)] ? size_t(t) : 0;
      while (j >= thread_begin_[chunk + 1]) ++chunk;
      incoming_slot_[thread_incoming_[chunk] + next[j]++] = first + e;
    }
  });

  timers.add("contact", watch.seconds());
  watch.restart();

  // 2. Gather per particle and integrate, Eq. 2.11–2.12 with β = rate · m.
  const CentralDifference integrator = CentralDifference::with_damping(dt, settings.damping_rate_1_s);
  const Vec<Dim> g = settings.gravity;
  const auto particles_before = [](size_t i) { return i; };
  pool.parallel_for_adaptive(n, particles_before, motion_split_, [&](size_t begin, size_t end, int t) {
    double max_d2 = 0;
    long long bad = -1;
    for (size_t i = begin; i < end; ++i) {
      Vec<Dim> f = wall_force_[i] + P.external_force[i] + P.mass[i] * g;
      Angular<Dim> arm = zero_angular<Dim>();
      for (uint32_t c = own_first_[i]; c < own_end_[i]; ++c) {
        f += contact_force_[c];
        arm += contact_arm_[c];
      }
      for (uint32_t e = incoming_start_[i]; e < incoming_start_[i + 1]; ++e) {
        const uint32_t c = incoming_slot_[e];
        f -= contact_force_[c];  // the partner takes −F
        arm += contact_arm_[c];
      }
      const Angular<Dim> torque = wall_torque_[i] + P.radius[i] * arm;
      P.force[i] = f;
      integrator.update<Dim>(P.mass[i], P.inertia[i], f, torque, P.position[i], P.velocity[i],
                             P.angular_velocity[i]);
      const double d2 = squared_norm(P.position[i] - reference_position_[i]);
      if (!std::isfinite(d2)) {
        if (bad < 0) bad = (long long)i;
      } else {
        max_d2 = std::max(max_d2, d2);
      }
    }
    thread_max_[size_t(t)] = max_d2;
    thread_bad_[size_t(t)] = bad;
  });

  timers.add("motion", watch.seconds());
  counters_.contacts = 0;
  counters_.wall_contacts = 0;
  counters_.max_overlap_ratio = 0;
  size_t worst_particle = 0;
  for (int t = 0; t < threads; ++t) {
    if (thread_overlap_[size_t(t)] > counters_.max_overlap_ratio)
      worst_particle = size_t(thread_worst_[size_t(t)]);
    max_displacement2_ = std::max(max_displacement2_, thread_max_[size_t(t)]);
    counters_.contacts += thread_contacts_[size_t(t)];
    counters_.wall_contacts += thread_wall_contacts_[size_t(t)];
    counters_.max_overlap_ratio = std::max(counters_.max_overlap_ratio, thread_overlap_[size_t(t)]);
    if (thread_bad_[size_t(t)] >= 0)
      throw RuntimeFailure(format("particle {} has a non-finite position at step {}, t = {} s",
                                  P.id[size_t(thread_bad_[size_t(t)])], step, time_s));
  }
  if (counters_.max_overlap_ratio > settings.max_overlap_fraction)
    throw RuntimeFailure(format(
        "overlap reached {} of a radius (limit {}) at particle {} at {}, step {}, t = {} s: the "
        "time step is too large, the material too soft, or the particle is wedged (between a "
        "moving wall and a fixed one or packed particles)", counters_.max_overlap_ratio,
        settings.max_overlap_fraction, particles.id[worst_particle], describe<Dim>(particles.position[worst_particle]),
        step, time_s));
  ++step;
  time_s += dt;
}

template <int Dim>
void DemSystem<Dim>::advance(long long steps, ThreadPool& pool) {
  if (thread_max_.size() != size_t(pool.size())) thread_max_.assign(size_t(pool.size()), 0);
  std::visit(
      [&](const auto& law) {
        for (long long s = 0; s < steps; ++s) {
          if (needs_rebuild()) {
            for (size_t i = 0; i < particles.size(); ++i)
              for (int d = 0; d < Dim; ++d)
                if (!(particles.position[i][d] >= settings.domain_lo[d] &&
                      particles.position[i][d] <= settings.domain_hi[d]))
                  throw RuntimeFailure(format("particle {} left the domain at {} (step {}, t = {} s)",
                                              particles.id[i], describe<Dim>(particles.position[i]), step, time_s));
            rebuild(pool);
          }
          step_with(law, pool);
        }
      },
      model);
}

template <int Dim>
DemEnergy DemSystem<Dim>::energy() const {
  DemEnergy e;
  const auto& P = particles;
  const size_t nm = materials.size();
  for (size_t i = 0; i < P.size(); ++i)
    add_body_energy<Dim>(P.mass[i], P.inertia[i], P.position[i], P.velocity[i],
                         P.angular_velocity[i], settings.gravity, e);
  std::visit(
      [&](const auto& law) {
        for (size_t i = 0; i < P.size(); ++i) {
          const size_t mi = size_t(P.material[i]);
          for (uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k) {
            const uint32_t j = pairs_.partner[k];
            const double overlap =
                P.radius[i] + P.radius[j] - norm(P.position[j] - P.position[i]);
            if (overlap <= 0) continue;
            const ContactPair c{pair_material_[mi * nm + size_t(P.material[j])],
                                effective(P.radius[i], P.radius[j]), effective(P.mass[i], P.mass[j])};
            e.elastic += law.normal_energy(c, overlap);
          }
          for (uint32_t k = wall_list_.start[i]; k < wall_list_.start[i + 1]; ++k) {
            const Wall<Dim>& wall = walls[wall_list_.wall[k]];
            Vec<Dim> normal;
            const double gap = wall.present(time_s) ? wall.gap(P.position[i], P.radius[i], time_s, normal) : 1.0;
            if (gap >= 0) continue;
            const ContactPair c{pair_material_[mi * nm + size_t(wall.material)], P.radius[i], P.mass[i]};
            e.elastic += law.normal_energy(c, -gap);
          }
        }
      },
      model);
  return e;
}

namespace {
// Checkpoints from 2026-12-16 on start with this tag, hold the particle ids after the types, the
// histories member by member and no transposed pair index; earlier ones start with the time. The tag read as a double is a NaN, which no saved time is,
// so an old checkpoint is never mistaken for a new one.
constexpr uint64_t kStateWithIds = 0x7ff8'0000'5046'0002;

// Histories are stored member by member: in 2D the struct ends in 8 padding bytes (Vec2 is
// 16-byte aligned) whose contents a copy need not keep, and a checkpoint must not depend on them
// (a restarted run compares byte for byte with the uninterrupted one).
template <int Dim>
void put_histories(CheckpointWriter& out, const std::vector<ContactHistory<Dim>>& histories) {
  out.put<uint64_t>(histories.size());
  for (const auto& h : histories) for_each_member([&](const auto& value) { out.put(value); }, h);
}
template <int Dim>
std::vector<ContactHistory<Dim>> get_histories(CheckpointReader& in, bool member_by_member) {
  if (!member_by_member) return in.get_vector<ContactHistory<Dim>>();  // before 2026-12-16
  std::vector<ContactHistory<Dim>> histories(in.get<uint64_t>());
  for (auto& h : histories)
    for_each_member([&](auto& value) { value = in.get<std::remove_cvref_t<decltype(value)>>(); }, h);
  return histories;
}
}  // namespace

template <int Dim>
void DemSystem<Dim>::save(CheckpointWriter& out) const {
  out.put(kStateWithIds);
  out.put(time_s);
  out.put(step);
  const auto& P = particles;
  out.put_vector(P.position);
  out.put_vector(P.velocity);
  out.put_vector(P.angular_velocity);
  out.put_vector(P.force);
  out.put_vector(P.external_force);
  out.put_vector(P.radius);
  out.put_vector(P.mass);
  out.put_vector(P.inertia);
  out.put_vector(P.density);
  out.put_vector(P.material);
  out.put_vector(P.type);
  out.put_vector(P.id);
  out.put_vector(pairs_.start);
  out.put_vector(pairs_.partner);
  put_histories(out, pairs_.history);
  out.put_vector(wall_list_.start);
  out.put_vector(wall_list_.wall);
  put_histories(out, wall_list_.history);
  out.put_vector(reference_position_);
  out.put_vector(reference_wall_shift_);
  out.put(max_displacement2_);
  out.put(counters_.rebuilds);
}

template <int Dim>
void DemSystem<Dim>::load(CheckpointReader& in) {
  const auto first = in.get<uint64_t>();
  const bool with_ids = first == kStateWithIds;
  time_s = with_ids ? in.get<double>() : std::bit_cast<double>(first);
  step = in.get<long long>();
  auto& P = particles;
  P.position = in.get_vector<Vec<Dim>>();
  P.velocity = in.get_vector<Vec<Dim>>();
  P.angular_velocity = in.get_vector<Angular<Dim>>();
  P.force = in.get_vector<Vec<Dim>>();
  P.external_force = in.get_vector<Vec<Dim>>();
  P.radius = in.get_vector<double>();
  P.mass = in.get_vector<double>();
  P.inertia = in.get_vector<double>();
  P.density = in.get_vector<double>();
  P.material = in.get_vector<int32_t>();
  P.type = in.get_vector<int32_t>();
  if (with_ids) {
    P.id = in.get_vector<uint32_t>();
  } else {  // stored in creation order
    P.id.resize(P.size());
    std::iota(P.id.begin(), P.id.end(), 0u);
  }
  pairs_.start = in.get_vector<uint32_t>();
  pairs_.partner = in.get_vector<uint32_t>();
  pairs_.history = get_histories<Dim>(in, with_ids);
  if (!with_ids) {  // the transposed pair index of the old gather
    in.get_vector<uint32_t>();
    in.get_vector<uint32_t>();
  }
  wall_list_.start = in.get_vector<uint32_t>();
  wall_list_.wall = in.get_vector<uint32_t>();
  wall_list_.history = get_histories<Dim>(in, with_ids);
  reference_position_ = in.get_vector<Vec<Dim>>();
  reference_wall_shift_ = in.get_vector<Vec<Dim>>();
  max_displacement2_ = in.get<double>();
  counters_.rebuilds = in.get<long long>();
  mark_touching();
  counters_.listed_pairs = pairs_.pairs();
}

template class DemSystem<2>;
template class DemSystem<3>;

}  // namespace pfdem::dem
