// The thread pool runs every chunk of a loop exactly once, whichever thread takes it (a thread
// that finishes its own chunk takes chunks nobody has started), over many consecutive loops.
#include "pfdem/core/parallel.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace pfdem {
namespace {

TEST(ThreadPool, EveryChunkRunsOnceInEveryLoop) {
  for (int threads : {1, 2, 3, 5}) {
    ThreadPool pool(threads);
    std::vector<int> runs(size_t(threads), 0);
    for (int loop = 1; loop <= 20000; ++loop) {
      pool.run([&](int chunk) { ++runs[size_t(chunk)]; });
      for (int c = 0; c < threads; ++c) ASSERT_EQ(runs[size_t(c)], loop) << threads << " threads";
    }
  }
}

TEST(ThreadPool, BalancedChunksCoverTheRangeInOrder) {
  ThreadPool pool(3);
  const size_t n = 1000;
  // Work concentrated at the start, as in a half neighbour list of particles in random order.
  std::vector<size_t> prefix(n + 1, 0);
  for (size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + (n - i);
  std::vector<size_t> begin(3), end(3);
  pool.parallel_for_balanced(n, [&](size_t i) { return prefix[i]; },
                             [&](size_t b, size_t e, int t) {
                               begin[size_t(t)] = b;
                               end[size_t(t)] = e;
                             });
  EXPECT_EQ(begin[0], 0u);
  EXPECT_EQ(end[0], begin[1]);
  EXPECT_EQ(end[1], begin[2]);
  EXPECT_EQ(end[2], n);
  for (int t = 0; t < 3; ++t) {  // each third of the work, to one row
    const double share = double(prefix[end[size_t(t)]] - prefix[begin[size_t(t)]]) / double(prefix[n]);
    EXPECT_NEAR(share, 1.0 / 3, double(n) / double(prefix[n]));
  }
}

}  // namespace
}  // namespace pfdem
