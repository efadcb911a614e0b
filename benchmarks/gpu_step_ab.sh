#!/usr/bin/env bash
# Times the GPU step of this tree against other revisions', from the same states, alternated
# (ch2_gpu_dem --bench rows: 200000 GPU steps per row). The GPU machine has no git, so first here:
#   benchmarks/gpu_step_ab.sh prepare <rev> [<name>]  # git archive <rev> into
#                                   # gpu_baseline/<name>/src (ignored); <name> defaults to base
#   scripts/vendor_headers.sh       # third_party/, if missing
# then on the GPU machine, with carry ["third_party", "gpu_baseline"], all in ONE call (a later
# call that carries gpu_baseline again replaces the baselines' builds there):
#   benchmarks/gpu_step_ab.sh build tests 2d [3d <checkpoint> <t>] [at <case> <checkpoint> <t>]
#   e.g. 3d ch2_gpu_dem/results/h200_2026-12-20/die3d_20000_full/t0.1222.chk.gz 0.1222
#     build  every tree (this one, "new", in build/gpu; each prepared one in gpu_baseline/<name>/build)
#     tests  ctest -L gpu on every tree (log: $OUT/gputests.log for this one, runs/gpu-ab/gputests_<name>.log
#            for the others: the GPU machine returns at most 8 files)
#     2d     die2d_6000 from the committed CPU states at 0.0382, 0.0763, 0.130 s, 2 repetitions
#     3d     die3d_20000 from <checkpoint> (.chk or .chk.gz) at its time <t>, 2 repetitions
#     at     the same for any <case> (e.g. die2d_60000 from its packed state)
# Rows go to $OUT/ab_2d.txt, $OUT/ab_3d.txt, $OUT/ab_<case>.txt (columns of series/speedup.csv,
# header last in ab_2d.txt); each repetition times new, then the prepared trees in name order.
# The row is timed at t + 1 µs. A baseline older than 0030fbf (resume_index, die_filling_run.cpp)
# times nothing when restarted from the state of a run that timed moments of its own (the full3d
# state); the 2D CPU states work with any revision.
set -uo pipefail
cd "$(dirname "$0")/.."
source benchmarks/gpu_trees.sh
out=${OUT:-$PWD/runs/gpu-ab}
mkdir -p "$out"
options="-DCMAKE_BUILD_TYPE=Release -DPFDEM_THIRD_PARTY_DIR=$PWD/third_party/include -DPFDEM_BUILD_BENCHMARKS=OFF"
trees() { for d in gpu_baseline/*/src; do [ -d "$d" ] && basename "$(dirname "$d")"; done; }

bench() {  # bench <case> <state file> <t> <result file>
  local end moment
  moment=$(time_after "$3" 1e-6)
  end=$(time_after "$3" 1e-5)
  for rep in 1 2; do
    for tree in new $(trees); do
      local bin folder=runs/gpu-ab/$1_$3_${tree}_$rep
      bin=$(tree_binary "$tree")
      $bin --case "$1" --sim gpu --threads "$(nproc)" --restart "$2" --bench 200000 \
           --bench-cpu-steps "${CPU_STEPS:-300}" --set "speedup.moments=[$moment]" \
           --set run.end_time="$end" --set "run.snapshots=[]" --out "$folder" --overwrite \
           > "$folder.log" 2>&1 || { echo "$tree at $3 s failed:"; tail -3 "$folder.log"; continue; }
      echo "$1 t=$3 rep=$rep $tree: $(tail -1 "$folder/series/speedup.csv")" | tee -a "$4"
    done
  done
}

while [ $# -gt 0 ]; do
  action=$1
  shift
  case "$action" in
    prepare)
      rev=${1:?prepare <rev> [<name>]}
      shift
      name=base
      if [ $# -gt 0 ] && ! [[ $1 =~ ^(prepare|build|tests|2d|3d|at)$ ]]; then name=$1; shift; fi
      [[ $name =~ ^[A-Za-z0-9_.-]+$ && $name != new ]] ||
        { echo "prepare: '$name' is not a free tree name (letters, digits, _ . -; not new)" >&2; exit 2; }
      dir=gpu_baseline/$name/src
      rm -rf "gpu_baseline/$name" && mkdir -p "$dir"
      git archive "$rev" | tar -x -C "$dir" || exit 2
      find "$dir" -path '*/results/*' -delete  # states and figures are not needed there
      rm -rf "$dir/docs"
      ;;
    build)  # the trees side by side, each with the machine's cores
      mkdir -p runs/gpu-ab
      nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.sm --format=csv
      pids=()
      for tree in new $(trees); do
        src=. dir=build/gpu
        [ $tree = new ] || src=gpu_baseline/$tree/src dir=gpu_baseline/$tree/build
        { cmake -S $src -B $dir -G Ninja $options > /dev/null &&
            cmake --build $dir -j "$(nproc)" --target ch2_gpu_dem ch2_gpu_agreement_test; } \
          > "runs/gpu-ab/build_$tree.txt" 2>&1 &
        pids+=($!)
      done
      failed=0
      for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
      [ $failed = 0 ] || { tail -20 runs/gpu-ab/build_*.txt; exit 1; }
      ;;
    tests)
      for tree in new $(trees); do
        dir=build/gpu log=$out/gputests.log
        [ $tree = new ] || dir=gpu_baseline/$tree/build log=runs/gpu-ab/gputests_$tree.log
        (cd $dir && ctest -L gpu --output-on-failure -V) > "$log" 2>&1
        echo "== $tree"
        grep -E "Test +#|tests passed|difference|drift" "$log"
      done
      ;;
    2d)
      mkdir -p runs/gpu-ab
      for t in 0.0382 0.0763 0.130; do
        gunzip -c ch2_gpu_dem/results/cpu_2026-12-17/die2d_6000_one_diameter/t$t.chk.gz > runs/gpu-ab/2d_$t.chk
        CPU_STEPS=${CPU_STEPS:-2000} bench die2d_6000 runs/gpu-ab/2d_$t.chk $t "$out/ab_2d.txt"
      done
      head -1 runs/gpu-ab/die2d_6000_0.130_new_1/series/speedup.csv >> "$out/ab_2d.txt"
      ;;
    3d | at)
      mkdir -p runs/gpu-ab
      case_name=die3d_20000 result=$out/ab_3d.txt
      if [ "$action" = at ]; then
        case_name=${1:?at <case> <checkpoint> <t>} result=$out/ab_$1.txt
        shift
      fi
      state=${1:?$action [<case>] <checkpoint> <t>}
      case "$state" in
        *.gz) gunzip -c "$state" > "runs/gpu-ab/$case_name.chk"; state=runs/gpu-ab/$case_name.chk ;;
      esac
      bench "$case_name" "$state" "${2:?$action [<case>] <checkpoint> <t>}" "$result"
      shift 2
      ;;
    *) echo "unknown action '$action' (prepare <rev> | build | tests | 2d | 3d <checkpoint> <t> | at <case> <checkpoint> <t>)" >&2; exit 2 ;;
  esac
done
