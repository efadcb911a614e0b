#!/usr/bin/env bash
# Chapter 2 on the GPU machine (H100; no package registry there, DESIGN §2). Run here first:
#   scripts/vendor_headers.sh            # fills third_party/ (ignored by git; ~15 MB)
# then on the device, from the repository root, with `carry: ["third_party"]`, one stage a call
# (each stage fits one 10-minute command; the build is reused while the machine stays warm):
#   scripts/gpu_build_and_test.sh gputests    # build + ctest -L gpu
#   scripts/gpu_build_and_test.sh test        # build + ctest -L gpu + a die2d_6000 quick run
#   scripts/gpu_build_and_test.sh quick       # the three quick cases on the GPU, timed
#   scripts/gpu_build_and_test.sh probe       # each case to its first moment + its speed-up row
#                                             # (PFDEM_PROBE_CASES="die2d_6000:0.0382 ...": case:moment)
#   scripts/gpu_build_and_test.sh full2d      # die2d_6000 full on the GPU, Table 2.3 moments
#   scripts/gpu_build_and_test.sh full3d      # die3d_20000 full on the GPU, Table 2.6 moments
#   scripts/gpu_build_and_test.sh bench60000  # die2d_60000, Table 2.4 (call again to continue)
#   scripts/gpu_build_and_test.sh profile     # Nsight Compute: bandwidth of each kernel
#   scripts/gpu_build_and_test.sh profilequick  # the same on the quick die2d_6000 (minutes)
# Results go to $OUT/<stage>.tar.gz (run folders without checkpoints) and $OUT/<stage>.log;
# full2d/full3d/bench60000 also return $OUT/<stage>_latest.chk.gz, so a fresh machine continues
# the run: copy both files into an ignored folder (e.g. gpu_resume/), carry it, and call the
# stage with PFDEM_RESUME=gpu_resume.
# Speed-up rows time N = 200000 GPU steps (the thesis's N) and 2000 cpu / cpu-mt steps (serial
# 200000 steps would take hours); the table's speed-ups compare wall time per step.
set -euo pipefail
cd "$(dirname "$0")/.."
stage=${1:?usage: scripts/gpu_build_and_test.sh test|full2d|full3d|bench60000|profile}
out=${OUT:-$PWD/runs/gpu-out}
mkdir -p "$out"
log="$out/$stage.log"
exec > >(tee "$log") 2>&1

nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.sm --format=csv || true
cmake -S . -B build/gpu -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DPFDEM_THIRD_PARTY_DIR="$PWD/third_party/include" -DPFDEM_BUILD_BENCHMARKS=OFF
cmake --build build/gpu -j "$(nproc)" --target ch2_gpu_dem ch2_gpu_agreement_test
bin=build/gpu/bin/ch2_gpu_dem
runs=runs/gpu
threads=$(nproc)

pack() {  # pack <run folder>...
  tar czf "$out/$stage.tar.gz" --exclude=checkpoint "$@"
}

# run_gpu <run folder> <args...>: a GPU run stopped by SIGINT 40 s before the 10-minute limit,
# so it writes its checkpoint; calling the stage again on the warm machine continues it.
run_gpu() {
  local folder=$1
  shift
  # A run carried from an earlier machine (PFDEM_RESUME=<folder> holding this stage's
  # <stage>.tar.gz and <stage>_latest.chk.gz from $OUT of that call) continues from its checkpoint.
  if [ -n "${PFDEM_RESUME:-}" ] && [ ! -f "$folder/checkpoint/latest.chk" ]; then
    tar xzf "$PFDEM_RESUME/$stage.tar.gz"
    mkdir -p "$folder/checkpoint"
    gunzip -c "$PFDEM_RESUME/${stage}_latest.chk.gz" > "$folder/checkpoint/latest.chk"
  fi
  local start=(--overwrite)
  [ -f "$folder/checkpoint/latest.chk" ] && start=(--restart "$folder/checkpoint/latest.chk")
  local rc=0
  timeout -s INT "${PFDEM_STAGE_SECONDS:-560}" $bin "$@" --sim gpu --threads "$threads" \
    "${start[@]}" --out "$folder" || rc=$?
  pack "$folder"
  gzip -c "$folder/checkpoint/latest.chk" > "$out/${stage}_latest.chk.gz"
  ls -l "$out/${stage}_latest.chk.gz"
  [ $rc -eq 0 ] || echo "run stopped (exit $rc): call the stage again to continue from its checkpoint"
  return $rc
}

case "$stage" in
  gputests)
    (cd build/gpu && ctest -L gpu --output-on-failure -V)
    ;;
  test)
    (cd build/gpu && ctest -L gpu --output-on-failure -V)
    $bin --case die2d_6000 --quick --sim gpu --overwrite --out $runs/die2d_6000-quick-gpu
    $bin --case die2d_6000 --quick --sim cpu-mt --threads "$threads" --overwrite \
         --out $runs/die2d_6000-quick-cpu
    pack $runs/die2d_6000-quick-gpu $runs/die2d_6000-quick-cpu
    ;;
  quick)  # the three quick cases on the GPU, timed (their speedup.csv rows: gpu vs cpu, cpu-mt)
    for c in die2d_6000 die2d_60000 die3d_20000; do
      SECONDS=0
      $bin --case $c --quick --sim gpu --threads "$threads" --overwrite --out $runs/$c-quick-gpu
      echo "$c quick on the gpu: $SECONDS s wall"
    done
    pack $runs/die2d_6000-quick-gpu $runs/die2d_60000-quick-gpu $runs/die3d_20000-quick-gpu
    ;;
  probe)  # each case on the GPU up to its first Table 2.3/2.4/2.6 moment, then the speed-up row there
    for spec in ${PFDEM_PROBE_CASES:-die2d_6000:0.0382 die3d_20000:0.02454 die2d_60000:0.0575}; do
      set -- ${spec/:/ }
      SECONDS=0
      timeout -s INT "${PFDEM_PROBE_SECONDS:-170}" $bin --case "$1" --sim gpu --threads "$threads" \
        --bench 100000 --bench-cpu-steps 500 --set run.end_time="$2" --set "run.snapshots=[$2]" \
        --set "speedup.moments=[$2]" --overwrite --out "$runs/$1-probe" || echo "$1 probe stopped"
      echo "$1 probe to t = $2 s: $SECONDS s wall"
    done
    pack $runs/*-probe
    ;;
  full2d)  # Fig. 2.9 snapshots, die fill curve, Table 2.3 (0.305 s physical, 4.0e7 steps)
    run_gpu $runs/die2d_6000-gpu --case die2d_6000 --bench 200000 --bench-cpu-steps 2000
    ;;
  full3d)  # Fig. 2.10 snapshots, die fill curve, Table 2.6 (0.1222 s physical, 2.4e7 steps)
    run_gpu $runs/die3d_20000-gpu --case die3d_20000 --bench 200000 --bench-cpu-steps 300
    ;;
  bench60000)  # Table 2.4 at both moments (0.0575 s and 0.178 s: 2.3e7 steps, several calls)
    run_gpu $runs/die2d_60000-gpu --case die2d_60000 --bench 200000 --bench-cpu-steps 200 \
            --set run.end_time=0.178 --set 'run.snapshots=[0.0575, 0.178]'
    ;;
  profile)  # Nsight Compute on each case at its moment. ncu intercepts every launch even where it
    # does not profile (9e3 instead of 3.7e4 steps/s), so the case first runs to the moment without
    # it; then, from that run's final checkpoint, 1 µs further under ncu, whose speed-up row
    # profiles one rebuild + 16 steps (GpuDem::advance_profiled; --profile-from-start off).
    # --clock-control none: the clocks stay as the timed runs see them (device METHOD.md);
    # WarpStateStats: why the warps stall. Table per kernel: benchmarks/ncu_summary.py <csv>.
    # PFDEM_PROFILE_CASES holds case:moment, or case:moment:checkpoint (.chk or .chk.gz) to start
    # from a stored state at that moment instead of running there.
    command -v ncu
    for spec in ${PFDEM_PROFILE_CASES:-die2d_60000:0.0575 die3d_20000:0.02454}; do
      set -- ${spec//:/ }
      folder=$runs/$1-ncu
      if [ $# -ge 3 ]; then
        mkdir -p "$folder/checkpoint"
        case "$3" in
          *.gz) gunzip -c "$3" > "$folder/checkpoint/latest.chk" ;;
          *) cp "$3" "$folder/checkpoint/latest.chk" ;;
        esac
      else
        timeout -s INT "${PFDEM_PROBE_SECONDS:-170}" $bin --case "$1" --sim gpu --threads "$threads" \
          --set run.end_time="$2" --set "run.snapshots=[$2]" --set "speedup.moments=[]" \
          --overwrite --out "$folder" || { echo "$1: run to $2 s stopped"; continue; }
      fi
      moment=$(awk -v t="$2" 'BEGIN { printf "%.9g", t + 1e-6 }')
      end=$(awk -v t="$2" 'BEGIN { printf "%.9g", t + 2e-6 }')
      timeout -s INT 120 \
        ncu --clock-control none --profile-from-start off --graph-profiling node --launch-count 40 \
          --section SpeedOfLight --section MemoryWorkloadAnalysis --section Occupancy \
          --section LaunchStats --section WarpStateStats --section SchedulerStats --csv --page details \
          $bin --case "$1" --sim gpu --threads "$threads" --bench 1000 --bench-cpu-steps 20 \
               --restart "$folder/checkpoint" --set run.end_time="$end" --set "run.snapshots=[$end]" \
               --set "speedup.moments=[$moment]" --out "$folder" > "$out/ncu_$1.csv" \
        || echo "$1 profile stopped"
    done
    pack $runs/*-ncu
    ;;
  profilequick)  # Nsight Compute on the quick die2d_6000 (1500 discs) at 0.0382 s: one rebuild +
    # 16 steps; the quick case is short enough to run to the moment under ncu
    command -v ncu
    timeout -s INT 200 \
      ncu --clock-control none --profile-from-start off --graph-profiling node --launch-count 40 \
        --section SpeedOfLight --section MemoryWorkloadAnalysis --section Occupancy \
        --section LaunchStats --section WarpStateStats --section SchedulerStats --csv --page details \
        $bin --case die2d_6000 --quick --sim gpu --threads "$threads" --bench 1000 --bench-cpu-steps 20 \
             --set run.end_time=0.0382 --set "run.snapshots=[0.0382]" --set "speedup.moments=[0.0382]" \
             --overwrite --out $runs/die2d_6000-quick-ncu > "$out/ncu_die2d_6000_quick.csv" \
      || echo "profile stopped"
    ;;
  *) echo "unknown stage '$stage'" >&2; exit 2 ;;
esac
echo "stage $stage done; results in $out"
