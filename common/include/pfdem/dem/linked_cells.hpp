// Linked-cell contact search of the thesis (§2.3, Fig. 2.2). The domain is divided into boxes;
// each particle is mapped into every box its circumscribing square/cube of side 2(R + TOL)
// touches, and two particles sharing a box are candidates. A candidate pair is kept in the
// neighbour list when its surface gap is below 2 TOL; the list is rebuilt only after some
// particle (or moving wall) has moved more than XRES ≤ TOL since the last rebuild, which keeps
// every pair that can touch in the list.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "pfdem/core/parallel.hpp"
#include "pfdem/core/vec.hpp"
#include "pfdem/dem/contact_history.hpp"

namespace pfdem::dem {

// Half neighbour list in CSR form: for particle i, partners j > i in ascending order at
// [start[i], start[i+1]), each with its contact history.
template <int Dim>
struct NeighborList {
  std::vector<uint32_t> start{0};
  std::vector<uint32_t> partner;
  std::vector<ContactHistory<Dim>> history;
  size_t pairs() const { return partner.size(); }
};

template <int Dim>
class LinkedCells {
 public:
  // Boxes of side >= box_size covering [lo, hi]; particles outside map to the border boxes.
  // The side grows when more than `max_boxes` boxes would be needed (sparse, large domains).
  LinkedCells(const Vec<Dim>& lo, const Vec<Dim>& hi, double box_size, size_t max_boxes = 1u << 24);

  // Rebuilds `list` for the current positions, keeping the history of pairs already listed.
  void rebuild(const std::vector<Vec<Dim>>& position, const std::vector<double>& radius,
               double tolerance, NeighborList<Dim>& list, ThreadPool& pool);

  const std::array<int, Dim>& boxes() const { return boxes_; }
  double box_size(int d) const { return size_[d]; }

 private:
  struct Range {
    std::array<int, Dim> lo, hi;
  };
  Vec<Dim> lo_;
  std::array<double, Dim> size_;
  std::array<int, Dim> boxes_;
  std::vector<Range> ranges_;
  std::vector<uint32_t> box_start_, box_entries_;
  std::vector<std::vector<uint32_t>> thread_partners_;
  std::vector<std::vector<uint32_t>> thread_counts_;
};

// The particles in the order of cells of side `cell` from `lo`, row by row (x fastest, then y,
// then z, as the boxes are numbered): particles close in space get close indices, so the two
// bodies of a contact share cache lines, and a thread's range of particles is a slab of space.
// order[i] is the particle to store at index i; particles in one cell keep their order. (A
// Z-order curve was 6 % slower on the 3D bed of benchmarks/dem_bed_bench.cpp.)
template <int Dim>
std::vector<uint32_t> spatial_order(const std::vector<Vec<Dim>>& position, const Vec<Dim>& lo,
                                    double cell);

// All pairs with gap < 2 tol by brute force (the reference the tests compare against).
template <int Dim>
std::vector<std::pair<uint32_t, uint32_t>> brute_force_pairs(
    const std::vector<Vec<Dim>>& position, const std::vector<double>& radius, double tolerance);

}  // namespace pfdem::dem
