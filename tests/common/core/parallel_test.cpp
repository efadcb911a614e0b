// The thread pool runs every chunk of a loop exactly once, whichever thread takes it (a thread
// that finishes its own chunk takes chunks nobody has started), over many consecutive loops; the
// adaptive split starts from the cost model and learns the real costs from the chunks' times.
#include "pfdem/core/parallel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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

TEST(ThreadPool, AdaptiveChunksFirstSplitTheModelledWorkEvenly) {
  ThreadPool pool(3);
  const size_t n = 1000;
  // Work concentrated at the start, as in a half neighbour list of particles in random order.
  std::vector<size_t> prefix(n + 1, 0);
  for (size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + (n - i);
  std::vector<size_t> begin(3), end(3);
  AdaptiveSplit split;
  pool.parallel_for_adaptive(n, [&](size_t i) { return prefix[i]; }, split,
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
  // Every chunk was timed: its speed (work units per second, ~1e10 here) pulled the average up
  // from its initial 1, by the clamped step 1 → 1.1.
  for (double speed : split.speeds()) EXPECT_GT(speed, 1.05);
}

// Items of [0, 600) cost 3 time units each, the rest 1, while the model says all cost the same:
// fed the times the chunks would take, the split moves until the chunks take equal time
// (boundary 400 of 1200: 400 × 3 = 1200 = 200 × 3 + 600 × 1), and one sample 100 times too slow
// (a descheduled thread) moves it by at most a few per cent.
TEST(AdaptiveSplit, LearnsUnequalCostsFromMeasuredTimes) {
  const size_t n = 1200;
  const auto cost = [](size_t b, size_t e) {
    const size_t heavy = std::min(e, size_t(600)) - std::min(b, size_t(600));
    return 3.0 * double(heavy) + double(e - b - heavy);
  };
  const auto items = [](size_t i) { return i; };
  AdaptiveSplit split;
  std::vector<size_t> bounds = split.plan(n, 2, items);
  EXPECT_EQ(bounds, (std::vector<size_t>{0, 600, n}));  // the model's even split first
  for (int call = 0; call < 200; ++call) {
    for (int c = 0; c < 2; ++c) split.measured(c, 1e-6 * cost(bounds[size_t(c)], bounds[size_t(c) + 1]));
    bounds = split.plan(n, 2, items);
  }
  EXPECT_NEAR(double(bounds[1]), 400, 4);
  const double t0 = cost(0, bounds[1]), t1 = cost(bounds[1], n);
  EXPECT_NEAR(t0 / t1, 1.0, 0.02);

  split.measured(0, 100 * 1e-6 * t0);
  split.measured(1, 1e-6 * t1);
  bounds = split.plan(n, 2, items);
  EXPECT_NEAR(double(bounds[1]), 400, 0.05 * 400);  // 3.4 % with the clamp, 6.8 % without

  // A chunk that keeps taking far longer still gets a tenth of the fastest one's share.
  for (int call = 0; call < 500; ++call) {
    split.measured(0, 1.0);
    split.measured(1, 1e-6 * cost(bounds[1], n));
    bounds = split.plan(n, 2, items);
  }
  EXPECT_NEAR(double(bounds[1]), double(n) / 11, 1);
}

}  // namespace
}  // namespace pfdem
