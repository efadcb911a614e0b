#include "pfdem/dem/linked_cells.hpp"

#include <algorithm>
#include <cmath>

namespace pfdem::dem {

template <int Dim>
LinkedCells<Dim>::LinkedCells(const Vec<Dim>& lo, const Vec<Dim>& hi, double box_size,
                              size_t max_boxes)
    : lo_(lo) {
  auto count = [&](double side) {
    double total = 1;
    for (int d = 0; d < Dim; ++d) total *= std::max(1.0, std::floor((hi[d] - lo[d]) / side));
    return total;
  };
  while (count(box_size) > double(max_boxes)) box_size *= 1.25;
  for (int d = 0; d < Dim; ++d) {
    const double extent = hi[d] - lo[d];
    boxes_[d] = std::max(1, int(std::floor(extent / box_size)));
    size_[d] = extent / boxes_[d];
  }
}

template <int Dim>
void LinkedCells<Dim>::rebuild(const std::vector<Vec<Dim>>& position,
                               const std::vector<double>& radius, double tolerance,
                               NeighborList<Dim>& list, ThreadPool& pool) {
  const size_t n = position.size();
  ranges_.resize(n);
  size_t total_boxes = 1;
  for (int d = 0; d < Dim; ++d) total_boxes *= size_t(boxes_[d]);
  auto box_index = [&](const std::array<int, Dim>& c) {
    size_t index = 0;
    for (int d = Dim - 1; d >= 0; --d) index = index * size_t(boxes_[d]) + size_t(c[d]);
    return index;
  };
  // Map each particle's circumscribing square/cube, side 2(R + TOL), to a range of boxes.
  for (size_t i = 0; i < n; ++i) {
    for (int d = 0; d < Dim; ++d) {
      const double reach = radius[i] + tolerance;
      const auto cell = [&](double x) {
        return std::clamp(int(std::floor((x - lo_[d]) / size_[d])), 0, boxes_[d] - 1);
      };
      ranges_[i].lo[d] = cell(position[i][d] - reach);
      ranges_[i].hi[d] = cell(position[i][d] + reach);
    }
  }
  // Counting sort of (box, particle) entries.
  box_start_.assign(total_boxes + 1, 0);
  auto for_each_box = [&](const Range& r, auto&& f) {
    std::array<int, Dim> c = r.lo;
    while (true) {
      f(c);
      int d = 0;
      for (; d < Dim; ++d) {
        if (++c[d] <= r.hi[d]) break;
        c[d] = r.lo[d];
      }
      if (d == Dim) return;
    }
  };
  for (size_t i = 0; i < n; ++i)
    for_each_box(ranges_[i], [&](const auto& c) { ++box_start_[box_index(c) + 1]; });
  for (size_t b = 0; b < total_boxes; ++b) box_start_[b + 1] += box_start_[b];
  box_entries_.resize(box_start_[total_boxes]);
  {
    std::vector<uint32_t> fill(box_start_.begin(), box_start_.end() - 1);
    for (size_t i = 0; i < n; ++i)
      for_each_box(ranges_[i], [&](const auto& c) { box_entries_[fill[box_index(c)]++] = uint32_t(i); });
  }

  // Candidates j > i sharing a box; a pair is examined only in its first common box (the box at
  // the lower corner of the overlap of the two ranges), so it is found once.
  const int threads = pool.size();
  thread_partners_.resize(size_t(threads));
  thread_counts_.resize(size_t(threads));
  const double two_tol = 2 * tolerance;
  pool.parallel_for(n, [&](size_t begin, size_t end, int t) {
    auto& partners = thread_partners_[size_t(t)];
    auto& counts = thread_counts_[size_t(t)];
    partners.clear();
    counts.assign(end - begin, 0);
    for (size_t i = begin; i < end; ++i) {
      const size_t first = partners.size();
      for_each_box(ranges_[i], [&](const auto& c) {
        const size_t b = box_index(c);
        for (uint32_t e = box_start_[b]; e < box_start_[b + 1]; ++e) {
          const uint32_t j = box_entries_[e];
          if (j <= i) continue;
          bool first_common = true;
          for (int d = 0; d < Dim; ++d)
            first_common &= std::max(ranges_[i].lo[d], ranges_[j].lo[d]) == c[d];
          if (!first_common) continue;
          const double reach = radius[i] + radius[j] + two_tol;
          if (squared_norm(position[j] - position[i]) < reach * reach) partners.push_back(j);
        }
      });
      std::sort(partners.begin() + long(first), partners.end());
      counts[i - begin] = uint32_t(partners.size() - first);
    }
  });

  // Assemble the new CSR list and carry over the history of pairs that were already listed.
  NeighborList<Dim> next;
  next.start.assign(n + 1, 0);
  for (int t = 0; t < threads; ++t) {
    const auto [begin, end] = ThreadPool::chunk(n, t, threads);
    for (size_t i = begin; i < end; ++i) next.start[i + 1] = thread_counts_[size_t(t)][i - begin];
  }
  for (size_t i = 0; i < n; ++i) next.start[i + 1] += next.start[i];
  next.partner.reserve(next.start[n]);
  for (int t = 0; t < threads; ++t)
    next.partner.insert(next.partner.end(), thread_partners_[size_t(t)].begin(),
                        thread_partners_[size_t(t)].end());
  next.history.assign(next.partner.size(), ContactHistory<Dim>{});
  const bool has_old = list.start.size() == n + 1;
  pool.parallel_for(n, [&](size_t begin, size_t end, int) {
    for (size_t i = begin; has_old && i < end; ++i) {
      uint32_t a = list.start[i], a_end = list.start[i + 1];
      for (uint32_t k = next.start[i]; k < next.start[i + 1]; ++k) {
        while (a < a_end && list.partner[a] < next.partner[k]) ++a;
        if (a < a_end && list.partner[a] == next.partner[k]) next.history[k] = list.history[a];
      }
    }
  });
  list = std::move(next);
}

template <int Dim>
std::vector<uint32_t> spatial_order(const std::vector<Vec<Dim>>& position, const Vec<Dim>& lo,
                                    double cell) {
  constexpr int bits = 64 / Dim;  // per coordinate: 32 in 2D, 21 in 3D
  constexpr double top = double((uint64_t(1) << bits) - 1);
  std::vector<std::pair<uint64_t, uint32_t>> keyed(position.size());
  for (size_t i = 0; i < position.size(); ++i) {
    uint64_t key = 0;  // the cell's coordinates, the last one most significant
    for (int d = 0; d < Dim; ++d)
      key |= uint64_t(std::clamp(std::floor((position[i][d] - lo[d]) / cell), 0.0, top)) << (d * bits);
    keyed[i] = {key, uint32_t(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<uint32_t> order(position.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = keyed[i].second;
  return order;
}

template <int Dim>
std::vector<std::pair<uint32_t, uint32_t>> brute_force_pairs(const std::vector<Vec<Dim>>& position,
                                                             const std::vector<double>& radius,
                                                             double tolerance) {
  std::vector<std::pair<uint32_t, uint32_t>> pairs;
  for (uint32_t i = 0; i < position.size(); ++i)
    for (uint32_t j = i + 1; j < position.size(); ++j) {
      const double reach = radius[i] + radius[j] + 2 * tolerance;
      if (squared_norm(position[j] - position[i]) < reach * reach) pairs.emplace_back(i, j);
    }
  return pairs;
}

template class LinkedCells<2>;
template class LinkedCells<3>;
template std::vector<uint32_t> spatial_order<2>(const std::vector<Vec<2>>&, const Vec<2>&, double);
template std::vector<uint32_t> spatial_order<3>(const std::vector<Vec<3>>&, const Vec<3>&, double);
template std::vector<std::pair<uint32_t, uint32_t>> brute_force_pairs<2>(
    const std::vector<Vec<2>>&, const std::vector<double>&, double);
template std::vector<std::pair<uint32_t, uint32_t>> brute_force_pairs<3>(
    const std::vector<Vec<3>>&, const std::vector<double>&, double);

}  // namespace pfdem::dem
