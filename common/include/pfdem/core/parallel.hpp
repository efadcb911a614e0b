// A small persistent thread pool for loops over particles or cells. Work is split into one
// contiguous chunk per thread, and a chunk's index (not the OS thread that runs it) is what the
// loop body sees, so results are deterministic for a given thread count (DESIGN §4). Each thread
// runs its own chunk first and then any chunk nobody has started: when a worker is not running
// (a machine busier than its cores, where the scheduler can hold a thread back for a whole time
// slice), the caller does its chunk instead of waiting for it.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <thread>
#include <utility>
#include <vector>

namespace pfdem {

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
  // Runs body(begin, end, thread_index) on contiguous chunks of [0, n) of about equal work, where
  // work(i) is the cost of [0, i) (non-decreasing, work(0) = 0): the thread boundaries are found
  // by bisection, so uneven loops (a half neighbour list, whose first particles hold most pairs)
  // split evenly at no cost per call.
  template <typename Work, typename Body>
  void parallel_for_balanced(size_t n, Work&& work, Body&& body) {
    if (size() == 1 || n < 2) {
      body(size_t(0), n, 0);
      return;
    }
    const double total = double(work(n));
    run([&](int t) {
      auto boundary = [&](int k) {
        if (k == 0) return size_t(0);
        if (k == size()) return n;
        const double target = total * double(k) / double(size());
        size_t lo = 0, hi = n;  // first i with work(i) >= target
        while (lo < hi) {
          const size_t mid = lo + (hi - lo) / 2;
          if (double(work(mid)) < target) lo = mid + 1; else hi = mid;
        }
        return lo;
      };
      body(boundary(t), boundary(t + 1), t);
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
