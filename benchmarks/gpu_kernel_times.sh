#!/usr/bin/env bash
# Mean duration of each kernel of the GPU step, per tree, from a stored state: Nsight Compute's
# gpu__time_duration over the step kernels of GpuDem::advance_profiled (one rebuild + 16 steps),
# caches and clocks as the run leaves them. Cheaper than gpu_kernel_stalls.sh (one metric), for
# telling which kernel a change moved. On the GPU machine, after `gpu_step_ab.sh build`:
#   benchmarks/gpu_kernel_times.sh <case> <checkpoint> <t> [<tree>...]   (default tree: new)
# Prints "<tree> <kernel> <launches> <mean µs>" rows, also to $OUT/kernel_times_<case>.txt.
set -uo pipefail
cd "$(dirname "$0")/.."
source benchmarks/gpu_trees.sh
out=${OUT:-$PWD/runs/gpu-kernel-times}
mkdir -p "$out" runs/gpu-kernel-times
case_name=${1:?<case> <checkpoint> <t> [<tree>...]}
state=${2:?checkpoint}
moment_at=${3:?t}
shift 3
[ $# -gt 0 ] || set -- new
state=$(plain_state "$state" runs/gpu-kernel-times) || exit 2
moment=$(time_after "$moment_at" 1e-6)
end=$(time_after "$moment_at" 2e-6)
for tree in "$@"; do
  bin=$(tree_binary "$tree")
  [ -x "$bin" ] || { echo "$tree: no $bin (run gpu_step_ab.sh build first)"; continue; }
  csv=runs/gpu-kernel-times/${case_name}_$tree.csv
  timeout -s INT 120 \
    ncu --clock-control none --cache-control none --profile-from-start off --graph-profiling node \
      --metrics gpu__time_duration.sum --csv --print-units base \
      $bin --case "$case_name" --sim gpu --threads "$(nproc)" --bench 1000 --bench-cpu-steps 5 \
           --restart "$state" --set run.end_time="$end" --set "run.snapshots=[]" \
           --set "speedup.moments=[$moment]" --out "runs/gpu-kernel-times/run_$tree" --overwrite \
      > "$csv" 2> "$csv.err" || { echo "$tree: ncu stopped"; tail -3 "$csv.err"; }
  # Rows: "ID","Process ID",...,"Kernel Name",...,"Metric Name","Metric Unit","Metric Value"
  /usr/bin/env python3 - "$tree" "$csv" <<'PY' | tee -a "$out/kernel_times_$case_name.txt"
import csv, re, sys
tree, path = sys.argv[1], sys.argv[2]
rows = [r for r in csv.reader(open(path)) if len(r) > 5]
head = rows[0]
name, value = head.index("Kernel Name"), head.index("Metric Value")
times = {}
for r in rows[1:]:
    found = re.search(r"(\w+)\s*[<(]", r[name].replace("(anonymous namespace)", "anon"))
    kernel = found.group(1) if found else r[name][:40]
    times.setdefault(kernel, []).append(float(r[value].replace(",", "")) / 1e3)  # ns -> us
for kernel, t in sorted(times.items(), key=lambda kv: -sum(kv[1])):
    print(f"{tree} {kernel} {len(t)} {sum(t) / len(t):.2f}")
PY
done
