#!/usr/bin/env bash
# Chapter 3 DNS on the GPU machine (H100; no package registry there, DESIGN §2). Run here first:
#   scripts/vendor_headers.sh            # fills third_party/ (ignored by git)
# then on the device, from the repository root, with third_party travelling along:
#   scripts/ch3_gpu_stage.sh all SECONDS    # build, gpu tests, benchmark, then the full run
#   scripts/ch3_gpu_stage.sh test           # build, gpu tests, benchmark only
#   scripts/ch3_gpu_stage.sh full SECONDS   # continue the full run from its checkpoint
# `all` builds ch3 (Release, CUDA sm_90; or uses CH3_PREBUILT binaries), runs the ch3 gpu tests,
# the step benchmark at 320 × 200 × 200 and — when the tests pass — the full duct (Table 3.1
# grid, Re_τ = 300) on the GPU from the perturbed laminar field, stopped cleanly by
# time.max_wall_s so that the call ends SECONDS after it started (default 540) with its
# checkpoint written. The checkpoint (0.75 GB) stays on the device machine: `full` in the next
# call, while the machine is still warm (30 s idle, 30 min held), continues it with the same
# statistics start — the chain of runs of issue 7. Results: $OUT/ch3_gpu.log,
# $OUT/ch3_full.tar.gz (run folder without checkpoint and VTK). Extra --set for the full run:
# CH3_FULL_SETS; statistics start (s) instead of the estimate below: CH3_STATS_START.
set -uo pipefail
cd "$(dirname "$0")/.."
stage=${1:?usage: scripts/ch3_gpu_stage.sh all|test|full [SECONDS]}
budget=${2:-540}
start=$(date +%s)
out=${OUT:-$PWD/runs/gpu-out}
mkdir -p "$out"
exec > >(tee "$out/ch3_gpu.log") 2>&1
elapsed() { echo $(( $(date +%s) - start )); }

nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.sm,clocks.max.mem --format=csv || true
threads=$(nproc)
export LD_LIBRARY_PATH="$PWD/third_party/lib:/usr/local/cuda/lib64:${LD_LIBRARY_PATH:-}"
# Binaries built on the CPU machine for this one (CH3_PREBUILT: a folder of them, built with
# -static-libstdc++; CUDA and FFTW libraries from the paths above) save the build; otherwise build.
bin=build/gpu/bin
if [ -n "${CH3_PREBUILT:-}" ] && "$CH3_PREBUILT/ch3_dns_dem" --help > /dev/null 2>&1 \
   && "$CH3_PREBUILT/ch3_gpu_agreement_test" --gtest_list_tests > /dev/null 2>&1; then
  bin=$CH3_PREBUILT
  echo "using the prebuilt binaries in $bin"
else
  [ -n "${CH3_PREBUILT:-}" ] && { "$CH3_PREBUILT/ch3_dns_dem" --help 2>&1 | tail -3; echo "prebuilt binaries do not run here: building"; }
  cmake -S . -B build/gpu -G Ninja -DCMAKE_BUILD_TYPE=Release \
        -DPFDEM_THIRD_PARTY_DIR="$PWD/third_party/include" -DPFDEM_BUILD_BENCHMARKS=OFF > "$out/configure.log" 2>&1 \
    || { tail -30 "$out/configure.log"; exit 1; }
  grep -E "pfdem:|CUDA" "$out/configure.log" | head -5
  cmake --build build/gpu -j "$threads" --target ch3_dns_dem ch3_dns_bench ch3_gpu_agreement_test \
        dct_test poisson_passes_test gpu_step_replay_test || exit 1
fi
echo "built after $(elapsed) s"

run=runs/ch3_full_gpu
if [ "$stage" = full ] && [ -f "$run/checkpoint/latest.chk" ]; then
  stats_start=$(cat runs/ch3_full_gpu.stats_start)
  wall=$(( budget - $(elapsed) - 45 ))
  echo "continuing $run: max_wall_s = $wall, statistics from t = $stats_start s"
  $bin/ch3_dns_dem --case ch3_dns_dem/cases/duct_single_phase.toml --device gpu --threads "$threads" \
    --restart "$run/checkpoint/latest.chk" --out $run \
    --set time.max_wall_s=$wall --set output.snapshot_interval=0 \
    --set output.checkpoint_every=100000000 --set output.history_every=20 \
    --set statistics.start_time=$stats_start ${CH3_FULL_SETS:-}
  echo "full run exit $? after $(elapsed) s"
  tar czf "$out/ch3_full.tar.gz" --exclude=checkpoint --exclude=vtk -C runs ch3_full_gpu
  ls -la "$out"
  exit 0
fi

tests_ok=1
$bin/dct_test || tests_ok=0
$bin/poisson_passes_test || tests_ok=0
$bin/gpu_step_replay_test || tests_ok=0
$bin/ch3_gpu_agreement_test || tests_ok=0
echo "tests ok = $tests_ok after $(elapsed) s"

$bin/ch3_dns_bench 320 200 200 100 "$threads" gpu
echo "bench done after $(elapsed) s"
[ "$stage" = test ] && exit 0
if [ "$tests_ok" != 1 ]; then echo "gpu tests failed: no full run"; exit 1; fi

# The full run: everything but ~60 s (initial field, final statistics, packing) goes to steps.
# Statistics start after the transition (≥ 2 s, 3 turnovers; the quick grid is turbulent after
# 1.5 s) and cover the last 20 turnovers (13.3 s) if the run gets that far, else its second half;
# the simulated time is estimated from the benchmark's ms/step and Δt ≈ 1.25e-4 s.
wall=$(( budget - $(elapsed) - 60 ))
ms=$(awk '/^time per step/ {print $4}' "$out/ch3_gpu.log" | tail -1)
stats_start=$(awk -v w="$wall" -v ms="${ms:-10}" 'BEGIN { t = w / (ms * 1e-3) * 1.25e-4;
  s = t - 13.3; if (s > 0.5 * t) s = 0.5 * t; if (s < 2.0) s = 2.0; printf "%.1f", s }')
[ -n "${CH3_STATS_START:-}" ] && stats_start=$CH3_STATS_START  # e.g. for a planned chain
mkdir -p runs
echo "full run: max_wall_s = $wall, $ms ms/step in the benchmark, statistics from t = $stats_start s"
echo "$stats_start" > runs/ch3_full_gpu.stats_start
$bin/ch3_dns_dem --case ch3_dns_dem/cases/duct_single_phase.toml --device gpu --threads "$threads" --overwrite --out $run \
  --set time.max_wall_s=$wall --set output.snapshot_interval=0 \
  --set output.checkpoint_every=100000000 --set output.history_every=20 \
  --set statistics.start_time=$stats_start ${CH3_FULL_SETS:-}
echo "full run exit $? after $(elapsed) s"
tar czf "$out/ch3_full.tar.gz" --exclude=checkpoint --exclude=vtk -C runs ch3_full_gpu
ls -la "$out"
