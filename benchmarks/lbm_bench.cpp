// LBM collide-and-stream speed (MLUPS) next to the memory bandwidth measured in the same run.
// Bytes-per-node model of the two-lattice step (lbm/fluid.hpp): q·8 bytes read + q·8 written
// (D2Q9 144 B, D3Q15 240 B), plus q·8 of write-allocate that, as in STREAM, is not counted. So the
// bound is MLUPS_max = (copy bandwidth counted as read + write) / (2·q·8 B), with the copy done
// by ordinary stores (the "scale" kernel a = s·b, which the compiler cannot turn into a
// non-temporal memcpy). Run: build/bin/lbm_bench (see benchmarks/run_lbm_peer.sh).
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include "pfdem/lbm/d2q9.hpp"
#include "pfdem/lbm/d3q15.hpp"
#include "pfdem/lbm/fluid.hpp"
#include "pfdem/core/parallel.hpp"

namespace {

using namespace pfdem::lbm;

// 2 × 64 MiB: well beyond the caches, like the lattices (D2Q9 1024²: 2 × 72 MiB).
constexpr std::size_t copy_doubles = std::size_t{8} << 20;

void BM_MemoryScaleCopy(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  pfdem::ThreadPool pool(threads);
  std::vector<double> a(copy_doubles, 1.0), b(copy_doubles, 2.0);
  const double s = 1.000001;
  for (auto _ : state) {
    pool.parallel_for(copy_doubles, [&](std::size_t begin, std::size_t end, int) {
      double* __restrict dst = a.data();
      const double* __restrict src = b.data();
      for (std::size_t i = begin; i < end; ++i) dst[i] = s * src[i];
    });
    a.swap(b);
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * 2 * 8 * copy_doubles);
}
BENCHMARK(BM_MemoryScaleCopy)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

template <class L>
void BM_CollideStream(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0)), n = static_cast<int>(state.range(1));
  std::array<int, L::dim> size;
  size.fill(n);
  Fluid<L> fluid(Grid<L::dim>(size), 0.8, Boundaries<L::dim>{}, threads);  // periodic box
  for (std::size_t c = 0; c < fluid.grid().cells(); c += 7) {
    pfdem::Vec<L::dim> u = pfdem::Vec<L::dim>::Zero();
    u[0] = 0.01;
    fluid.set_equilibrium(c, 1.01, u);
  }
  fluid.step();  // first touch of the second lattice
  for (auto _ : state) fluid.step();
  const double updates = static_cast<double>(state.iterations()) * fluid.grid().cells();
  state.counters["MLUPS"] = benchmark::Counter(updates * 1e-6, benchmark::Counter::kIsRate);
  state.SetBytesProcessed(static_cast<int64_t>(updates * 2 * 8 * L::q));
}
// n = 128 (D2Q9) and 24 (D3Q15) fit in the caches: their rate is the core's limit, to hold
// against the memory-bound sizes (1024², 96³).
BENCHMARK_TEMPLATE(BM_CollideStream, D2Q9)
    ->ArgsProduct({{1, 2}, {128, 1024}})
    ->ArgNames({"threads", "n"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_CollideStream, D3Q15)
    ->ArgsProduct({{1, 2}, {24, 96}})
    ->ArgNames({"threads", "n"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
