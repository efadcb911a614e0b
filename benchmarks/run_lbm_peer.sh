#!/usr/bin/env bash
# Builds and runs the LBM speed benchmark (benchmarks/lbm_bench.cpp) and the Palabos peer
# (benchmarks/peers/palabos_d2q9.cpp: D2Q9 BGK, periodic 1024², double, one core), then prints
# MLUPS, the memory-bandwidth bound and the pfdem/Palabos ratio. The machine may be shared: each
# number is the best of `repeats` runs.
# Usage: benchmarks/run_lbm_peer.sh [build-dir (build/bench)] [repeats (5)]
# Needs Palabos: scripts/setup.sh --with-peers (Debian libplb-dev).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build/bench}"
repeats="${2:-5}"

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS_RELEASE="-O3 -DNDEBUG -march=native" > /dev/null
ninja -C "$build" -j2 lbm_bench
[ -x "$build/bin/palabos_d2q9" ] || ninja -C "$build" -j2 palabos_d2q9 || {
  echo "run_lbm_peer: Palabos not found; install it with scripts/setup.sh --with-peers" >&2
  exit 2
}

echo "date: $(date -u '+%Y-%m-%d %H:%M UTC')"
lscpu | head -n 12
echo "command: benchmarks/run_lbm_peer.sh $build $repeats"
# The default step (non-temporal stores on lattices beyond the caches) and, for comparison in the
# same run, ordinary stores (PFDEM_LBM_STREAMING_STORES=0), alternated so that load changes on a
# shared machine hit both alike.
for round in 1 2; do
  "$build/bin/lbm_bench" --benchmark_repetitions="$repeats" --benchmark_format=json \
    --benchmark_out="$build/lbm_bench_nt_$round.json" > /dev/null
  PFDEM_LBM_STREAMING_STORES=0 "$build/bin/lbm_bench" --benchmark_repetitions="$repeats" \
    --benchmark_format=json --benchmark_out="$build/lbm_bench_plain_$round.json" > /dev/null
done
palabos="$(taskset -c 0 "$build/bin/palabos_d2q9" 1024 200 "$repeats")"
echo "$palabos"

for variant in plain nt; do
echo "== pfdem step with ${variant/nt/non-temporal} stores (best of both rounds)"
python3 - "$build/lbm_bench_${variant}_1.json" "$build/lbm_bench_${variant}_2.json" "$palabos" <<'PY'
import json, re, sys
runs = [b for f in sys.argv[1:3] for b in json.load(open(f))["benchmarks"] if b.get("run_type") == "iteration"]
sys.argv = [sys.argv[0], None, sys.argv[3]]
# MLUPS is a rate counter (already per second, in millions); bytes_per_second is in bytes/s.
def best(prefix, key):
    return max(b[key] for b in runs if b["name"].startswith(prefix))
copy = {t: best(f"BM_MemoryScaleCopy/{t}/", "bytes_per_second") for t in (1, 2)}
palabos = float(re.search(r"([0-9.]+) MLUPS", sys.argv[2]).group(1))
print(f"memory copy (a = s*b, read+write counted): 1 thread {copy[1]/1e9:.1f} GB/s, "
      f"2 threads {copy[2]/1e9:.1f} GB/s")
for lattice, q, n in (("D2Q9", 9, 1024), ("D3Q15", 15, 96)):
    for t in (1, 2):
        mlups = best(f"BM_CollideStream<{lattice}>/threads:{t}/n:{n}/", "MLUPS")
        bound = copy[t] / (2 * 8 * q) / 1e6
        print(f"pfdem {lattice} {n}^{2 if q == 9 else 3} periodic, {t} thread(s): {mlups:6.1f} MLUPS, "
              f"bound {bound:6.1f} MLUPS ({2*8*q} B/node), {100*mlups/bound:5.1f} % of bound")
pf = best("BM_CollideStream<D2Q9>/threads:1/n:1024/", "MLUPS")
bound = copy[1] / 144 / 1e6
print(f"Palabos D2Q9 1024^2, 1 core: {palabos:.1f} MLUPS ({100*palabos/bound:.1f} % of the same bound); "
      f"pfdem/Palabos = {pf/palabos:.2f}")
PY
done
