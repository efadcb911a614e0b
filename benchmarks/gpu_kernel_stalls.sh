#!/usr/bin/env bash
# Where one kernel of the GPU step waits: Nsight Compute's warp-state statistics and its stall
# samples per SASS instruction (SourceCounters), for one launch of the kernel in each tree that
# benchmarks/gpu_step_ab.sh built ("new" is this tree; the others are its prepared ones), from a
# stored state. On the GPU machine, after `gpu_step_ab.sh build` (same call or same warm machine):
#   benchmarks/gpu_kernel_stalls.sh <kernel> <case> <checkpoint> <t> [<tree>...]
#   e.g. contact_forces die2d_60000 <.../bench60000_latest.chk.gz> 0.151679 new base
# <kernel>: a part of the kernel's name (contact_forces, gather_and_integrate). The launch
# profiled is the fourth of that kernel after the rebuild that starts the profiled range
# (GpuDem::advance_profiled), with the caches as the step leaves them (--cache-control none).
# Writes $OUT/stalls_<kernel>.tar.gz (one file: the device machine returns few), holding per
# tree <tree>.csv (the details page), <tree>_raw.csv (every metric collected, the stall reasons
# among them), <tree>_source.csv (per SASS instruction: stall samples, executions) and
# <tree>.sass (cuobjdump of the kernel's instantiations).
# Summaries: /usr/bin/python3 benchmarks/ncu_summary.py <tree>.csv; the largest stall counts per
# instruction: benchmarks/ncu_stalls.py <tree>_source.csv <tree>_raw.csv
set -uo pipefail
cd "$(dirname "$0")/.."
source benchmarks/gpu_trees.sh
out=${OUT:-$PWD/runs/gpu-stalls}
mkdir -p "$out" runs/gpu-stalls
kernel=${1:?<kernel> <case> <checkpoint> <t> [<tree>...]}
case_name=${2:?case}
state=${3:?checkpoint}
moment_at=${4:?t}
shift 4
[ $# -gt 0 ] || set -- new
files=runs/gpu-stalls/$kernel
rm -rf "$files" && mkdir -p "$files"
state=$(plain_state "$state" runs/gpu-stalls) || exit 2
moment=$(time_after "$moment_at" 1e-6)
end=$(time_after "$moment_at" 2e-6)
for tree in "$@"; do
  bin=$(tree_binary "$tree")
  [ -x "$bin" ] || { echo "$tree: no $bin (run gpu_step_ab.sh build first)"; continue; }
  report=runs/gpu-stalls/${kernel}_$tree
  timeout -s INT 150 \
    ncu --clock-control none --cache-control none --profile-from-start off --graph-profiling node \
      -k "regex:$kernel" --launch-skip 3 --launch-count 1 \
      --section SpeedOfLight --section Occupancy --section LaunchStats --section WarpStateStats \
      --section SchedulerStats --section MemoryWorkloadAnalysis --section SourceCounters \
      --import-source no -f -o "$report" \
      $bin --case "$case_name" --sim gpu --threads "$(nproc)" --bench 1000 --bench-cpu-steps 20 \
           --restart "$state" --set run.end_time="$end" --set "run.snapshots=[]" \
           --set "speedup.moments=[$moment]" --out "runs/gpu-stalls/run_$tree" --overwrite \
      > "$report.log" 2>&1 || { echo "$tree: ncu stopped"; tail -5 "$report.log"; }
  [ -f "$report.ncu-rep" ] || continue
  ncu -i "$report.ncu-rep" --csv --page details > "$files/$tree.csv"
  ncu -i "$report.ncu-rep" --csv --page raw > "$files/${tree}_raw.csv"
  ncu -i "$report.ncu-rep" --csv --page source --print-source sass > "$files/${tree}_source.csv" 2>&1 ||
    echo "$tree: this ncu prints no source page"
  cuobjdump -sass "$bin" 2>/dev/null |
    awk -v k="$kernel" '/Function :/ { keep = index($0, k) > 0 } keep' > "$files/$tree.sass"
  echo "$tree: $(grep -c . "$files/$tree.csv") detail rows, $(grep -c . "$files/${tree}_source.csv") source rows, $(grep -c . "$files/$tree.sass") SASS lines"
done
tar czf "$out/stalls_$kernel.tar.gz" -C runs/gpu-stalls "$kernel"
