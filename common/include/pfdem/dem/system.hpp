// A DEM system: particles, walls, materials and one contact model, advanced by the central-
// difference scheme with global damping (Eq. 2.8–2.12). Each step:
//   1. per particle i, over its half neighbour list: contact force of each pair (stored per
//      pair) and its wall contacts;
//   2. per particle, gather the forces of the touching pairs it takes part in (no atomics, same
//      order on any thread count), add gravity and external forces, integrate;
//   3. rebuild the neighbour list when a particle or moving wall has moved more than XRES.
// Results are bit-identical for any thread count, so `cpu` and `cpu-mt` give the same run.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "pfdem/core/checkpoint.hpp"
#include "pfdem/core/parallel.hpp"
#include "pfdem/core/timer.hpp"
#include "pfdem/dem/contact_kinematics.hpp"
#include "pfdem/dem/contact_model.hpp"
#include "pfdem/dem/energy.hpp"
#include "pfdem/dem/integrator.hpp"
#include "pfdem/dem/linked_cells.hpp"
#include "pfdem/dem/material.hpp"
#include "pfdem/dem/particles.hpp"
#include "pfdem/dem/walls.hpp"

namespace pfdem::dem {

template <int Dim>
struct DemSettings {
  Vec<Dim> domain_lo = Vec<Dim>::Zero();
  Vec<Dim> domain_hi = Vec<Dim>::Ones();
  Vec<Dim> gravity = Vec<Dim>::Zero();
  double time_step_s = 0;
  double damping_rate_1_s = 0;     // global damping β = rate · m (Eq. 2.8), 0 by default
  double tolerance_m = 0;          // TOL of the contact search (§2.3)
  double rebuild_distance_m = 0;   // XRES ≤ TOL
  double box_size_m = 0;           // linked-cell box side (0: 2 (R_max + TOL))
  double max_overlap_fraction = 0.1;  // blow-up guard: overlap / radius of the smaller body
  bool reject_initial_overlap = true;  // DESIGN §4; off only for deliberately pre-stressed packings
  // Store the particles in spatial order (spatial_order, linked_cells.hpp) at every neighbour-
  // list rebuild: contacts then read nearby memory, which pays when particles are created or
  // mixed in random order. Indices change (Particles::id follows each particle), so only for
  // callers that keep no particle indices of their own.
  bool sort_at_rebuild = false;
};

struct DemCounters {
  long long rebuilds = 0;
  size_t listed_pairs = 0;
  size_t contacts = 0;        // particle-particle pairs in contact in the last step
  size_t wall_contacts = 0;
  double max_overlap_ratio = 0;  // largest overlap / radius seen in the last step
};

template <int Dim>
class DemSystem {
 public:
  Particles<Dim> particles;
  std::vector<Wall<Dim>> walls;
  std::vector<Material> materials;
  AnyContactModel model = HertzMindlin{};
  DemSettings<Dim> settings;
  double time_s = 0;
  long long step = 0;
  // Wall time per part of the step: "contact" (forces), "motion" (gather + Eq. 2.11–2.12),
  // "search" (neighbour-list rebuilds).
  SectionTimers timers;

  // Validates the set-up (InputError: overlapping or out-of-domain particles, XRES > TOL, a time
  // step above the Rayleigh step) and builds the contact lists. Call after filling the system.
  void initialize(ThreadPool& pool);
  // Advances `steps` steps. Throws RuntimeFailure on blow-up (NaN, a particle leaving the
  // domain, overlap beyond max_overlap_fraction) naming the particle, the step and the time.
  void advance(long long steps, ThreadPool& pool);

  // Smallest Rayleigh step over the particles, Eq. 2.13.
  double rayleigh_time_step() const;
  DemEnergy energy() const;
  const DemCounters& counters() const { return counters_; }
  const NeighborList<Dim>& neighbors() const { return pairs_; }
  // Material index by name (InputError listing the names when absent).
  int material_index(const std::string& name) const;

  void save(CheckpointWriter& out) const;
  void load(CheckpointReader& in);

  // Wall contact candidates of each particle (CSR) with their histories.
  struct WallList {
    std::vector<uint32_t> start{0};
    std::vector<uint32_t> wall;
    std::vector<ContactHistory<Dim>> history;
  };
  const WallList& wall_contacts() const { return wall_list_; }
  // Replaces the contact lists and their histories with those of another simulator of the same
  // state (the GPU simulator's, for output and checkpoints) and forces a rebuild before the next
  // step, which carries the histories over as usual.
  void adopt_contacts(NeighborList<Dim> pairs, WallList wall_list);
  const std::vector<PairMaterial>& pair_materials() const { return pair_material_; }
  size_t material_count() const { return materials.size(); }

 private:
  // A listed pair found touching in this step, with its squared distance from the test.
  struct TouchingPair {
    uint32_t pair, owner, partner;
    double dist2;
  };
  template <class Model>
  void step_with(const Model& model, ThreadPool& pool);
  // Forces of the touching pairs in slots [first, first + count); raises worst / worst_particle
  // to the largest overlap ratio.
  template <class Model>
  void touching_pair_forces(const Model& law, uint32_t first, size_t count, double& worst,
                            size_t& worst_particle);
  void rebuild(ThreadPool& pool);
  // Reorders the particles (sort_at_rebuild) and renumbers the lists' histories to match.
  void sort_particles();
  void rebuild_wall_list();
  bool needs_rebuild() const;
  void mark_touching();

  std::vector<PairMaterial> pair_material_;  // [a * materials + b]
  NeighborList<Dim> pairs_;
  WallList wall_list_;
  std::vector<uint8_t> touched_;             // per listed pair: touching in the last step
  std::vector<TouchingPair> touching_;      // this step's touching pairs, by slot
  std::vector<uint32_t> ended_;             // this step's pairs that separated (same chunking)
  // By slot (a touching pair's place in touching_): force and n × F_t on the pair's first particle.
  std::vector<Vec<Dim>> contact_force_;
  std::vector<Angular<Dim>> contact_arm_;
  // This step's touching pairs of each particle: as owner, the slots [own_first_, own_end_)
  // (its pairs are contiguous in touching_); as partner, the slots incoming_slot_[e] for e in
  // [incoming_start_[i], incoming_start_[i + 1]), in pair order. The gather adds the first and
  // subtracts the second in this order, the order of the GPU's gather.
  std::vector<uint32_t> own_first_, own_end_, incoming_start_, incoming_slot_;
  std::vector<Vec<Dim>> wall_force_;
  std::vector<Angular<Dim>> wall_torque_;
  std::vector<Vec<Dim>> reference_position_;  // positions at the last rebuild
  std::vector<Vec<Dim>> reference_wall_shift_;
  std::optional<LinkedCells<Dim>> cells_;
  double max_displacement2_ = 0;
  std::vector<double> thread_max_;
  std::vector<size_t> thread_contacts_, thread_wall_contacts_;
  std::vector<uint32_t> thread_first_;  // first slot of each thread's touching pairs
  // Per thread and particle: the pairs of that thread's list where the particle is the partner,
  // then where they go in incoming_slot_ (relative to the particle's chunk).
  std::vector<std::vector<uint32_t>> thread_particle_contacts_;
  std::vector<uint32_t> thread_begin_;  // first particle of each thread's chunk in step 1, then n
  // The partners of each thread's pairs lie in [lo, hi): its counts are valid only there.
  std::vector<uint32_t> thread_partners_lo_, thread_partners_hi_;
  std::vector<uint32_t> thread_incoming_;  // incoming pairs of the chunks before each chunk
  std::vector<double> thread_overlap_;
  std::vector<long long> thread_bad_, thread_worst_;
  DemCounters counters_;
  AdaptiveSplit contact_split_, motion_split_;  // step 1's and step 2's chunks (timing only)
};

}  // namespace pfdem::dem
