// A small persistent thread pool for loops over particles or cells. Work is split into one
// contiguous chunk per thread, and a chunk's index (not the OS thread that runs it) is what the
// loop body sees, so results are deterministic for a given thread count (DESIGN §4). Each thread
// runs its own chunk first and then any chunk nobody has started: when a worker is not running
// (a machine busier than its cores, where the scheduler can hold a thread back for a whole time
// slice), the caller does its chunk instead of waiting for it. AdaptiveSplit sizes the chunks
// of loops whose items cost unequal time.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <thread>
#include <utility>
#include <vector>

namespace pfdem {

// Chunk boundaries that learn from measured time. The first plan splits the modelled work
// work(i) evenly (bisection: no cost per particle); after that each chunk's measured speed (work
// per second, an exponential average with each sample clamped to a factor 2 of it, so that one
// descheduled time slice does not throw the split) sets its share of the work, so a chunk whose
// items cost more than the model says (denser packing, more contacts, a slower core) is given
// fewer of them in the next call. A share never falls below a tenth of the largest one: a chunk
// left without work would never be timed again.
class AdaptiveSplit {
 public:
  // Chunk c of [0, n) is [bounds[c], bounds[c + 1]) in the returned boundaries (chunks + 1).
  template <typename Work>
  const std::vector<size_t>& plan(size_t n, int chunks, Work&& work) {
    if (speed_.size() != size_t(chunks)) speed_.assign(size_t(chunks), 1.0);
    work_.assign(size_t(chunks), 0.0);
    bounds_.assign(size_t(chunks) + 1, n);
    bounds_[0] = 0;
    const double fastest = *std::max_element(speed_.begin(), speed_.end());
    const auto share = [&](int c) { return std::max(speed_[size_t(c)], kMinShare * fastest); };
    double speeds = 0;
    for (int c = 0; c < chunks; ++c) speeds += share(c);
    const double total = double(work(n));
    double before = 0;  // the shares of the chunks before boundary k
    for (int k = 1; k < chunks; ++k) {
      before += share(k - 1);
      const double target = total * before / speeds;
      size_t lo = bounds_[size_t(k) - 1], hi = n;  // first i with work(i) >= target
      while (lo < hi) {
        const size_t mid = lo + (hi - lo) / 2;
        if (double(work(mid)) < target) lo = mid + 1; else hi = mid;
      }
      bounds_[size_t(k)] = lo;
    }
    for (int c = 0; c < chunks; ++c)
      work_[size_t(c)] = double(work(bounds_[size_t(c) + 1])) - double(work(bounds_[size_t(c)]));
    return bounds_;
  }
  // Chunk c of the last plan took `seconds` (called by the thread that ran it).
  void measured(int chunk, double seconds) {
    const size_t c = size_t(chunk);
    if (!(seconds > 0) || !(work_[c] > 0)) return;
    const double sample = std::clamp(work_[c] / seconds, 0.5 * speed_[c], 2.0 * speed_[c]);
    speed_[c] += kGain * (sample - speed_[c]);
  }
  const std::vector<double>& speeds() const { return speed_; }

 private:
  static constexpr double kGain = 0.1;      // weight of the newest sample
  static constexpr double kMinShare = 0.1;  // of the fastest chunk's
  std::vector<size_t> bounds_;
  std::vector<double> work_, speed_;
};

class ThreadPool {
 public:
  explicit ThreadPool(int threads = 1);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return int(workers_.size()) + 1; }
  // Runs task(chunk) for chunk = 0 .. size() − 1, each once, spread over the threads (the caller
  // among them), and waits for all.
  void run(const std::function<void(int)>& task);
  // Runs body(begin, end, thread_index) on contiguous chunks of [0, n).
  template <typename Body>
  void parallel_for(size_t n, Body&& body) {
    if (size() == 1 || n < 2) {
      body(size_t(0), n, 0);
      return;
    }
    run([&](int t) {
      const auto [b, e] = chunk(n, t, size());
      body(b, e, t);
    });
  }
  // Runs body(begin, end, thread_index) on the contiguous chunks of [0, n) that `split` plans
  // from the cost model work(i) (the cost of [0, i), non-decreasing, work(0) = 0) and from the
  // time each chunk took in earlier calls, and times each chunk for the next plan. For loops
  // whose result does not depend on where the chunks end, only how long they take.
  template <typename Work, typename Body>
  void parallel_for_adaptive(size_t n, Work&& work, AdaptiveSplit& split, Body&& body) {
    if (size() == 1 || n < 2) {
      body(size_t(0), n, 0);
      return;
    }
    const std::vector<size_t>& bounds = split.plan(n, size(), work);
    run([&](int t) {
      const auto start = std::chrono::steady_clock::now();
      body(bounds[size_t(t)], bounds[size_t(t) + 1], t);
      split.measured(t, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    });
  }
  static std::pair<size_t, size_t> chunk(size_t n, int t, int threads) {
    const size_t per = n / size_t(threads), extra = n % size_t(threads);
    const size_t b = size_t(t) * per + std::min(size_t(t), extra);
    return {b, b + per + (size_t(t) < extra ? 1 : 0)};
  }

 private:
  void worker_loop(int index);
  void run_chunks(int first);
  std::vector<std::thread> workers_;
  std::vector<std::atomic<bool>> claimed_;  // chunk started by some thread in this run
  std::atomic<const std::function<void(int)>*> task_{nullptr};
  std::atomic<unsigned> generation_{0};
  std::atomic<int> pending_{0};  // chunks not finished
  std::atomic<bool> stopping_{false};
};

}  // namespace pfdem
