#include "pfdem/core/parallel.hpp"

#include <algorithm>
#include <chrono>

namespace pfdem {

namespace {
// Spin for up to ~0.2 ms (a DEM step of a few thousand particles takes tens of µs, and waking a
// sleeping thread costs about as much), then sleep on the atomic (C++20 wait/notify) so idle
// workers cost nothing while the main thread writes output.
template <typename T>
void wait_while_equal(const std::atomic<T>& value, T old) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::microseconds(200);
  for (unsigned spins = 1;; ++spins) {
    if (value.load(std::memory_order_acquire) != old) return;
#if defined(__x86_64__)
    __builtin_ia32_pause();
#endif
    if ((spins & 63u) == 0 && std::chrono::steady_clock::now() > give_up) break;
  }
  while (value.load(std::memory_order_acquire) == old) value.wait(old, std::memory_order_acquire);
}
}  // namespace

ThreadPool::ThreadPool(int threads) : claimed_(size_t(std::max(threads, 1))) {
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { worker_loop(i); });
}

ThreadPool::~ThreadPool() {
  stopping_.store(true);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (auto& w : workers_) w.join();
}

void ThreadPool::run(const std::function<void(int)>& task) {
  if (workers_.empty()) {
    task(0);
    return;
  }
  // Task and count first, then the chunks are released: a thread that claims a chunk (acquire)
  // sees both, also a worker still scanning the flags of the previous run.
  task_.store(&task, std::memory_order_relaxed);
  pending_.store(size(), std::memory_order_relaxed);
  for (auto& c : claimed_) c.store(false, std::memory_order_release);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  run_chunks(0);
  for (int left; (left = pending_.load(std::memory_order_acquire)) != 0;)
    wait_while_equal(pending_, left);
}

// Own chunk first (each thread keeps its particles in its cache from run to run), then the
// others that nobody has claimed.
void ThreadPool::run_chunks(int first) {
  for (int k = 0; k < size(); ++k) {
    const int chunk = (first + k) % size();
    if (claimed_[size_t(chunk)].exchange(true, std::memory_order_acq_rel)) continue;
    (*task_.load(std::memory_order_relaxed))(chunk);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

void ThreadPool::worker_loop(int index) {
  unsigned seen = 0;
  for (;;) {
    wait_while_equal(generation_, seen);
    seen = generation_.load(std::memory_order_acquire);
    if (stopping_.load()) return;
    run_chunks(index);
  }
}

}  // namespace pfdem
