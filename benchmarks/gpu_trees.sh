# Sourced by gpu_step_ab.sh, gpu_kernel_stalls.sh and gpu_kernel_times.sh: the trees that
# gpu_step_ab.sh builds and the stored states they run from.
tree_binary() {  # tree_binary <tree>: "new" is this tree, the others gpu_step_ab.sh's prepared ones
  if [ "$1" = new ]; then echo build/gpu/bin/ch2_gpu_dem; else echo "gpu_baseline/$1/build/bin/ch2_gpu_dem"; fi
}
plain_state() {  # plain_state <checkpoint> <scratch folder>: a .chk path (a .chk.gz is unpacked there)
  case "$1" in
    *.gz) gunzip -c "$1" > "$2/state.chk" && echo "$2/state.chk" ;;
    *) echo "$1" ;;
  esac
}
time_after() { awk -v t="$1" -v d="$2" 'BEGIN { printf "%.9g", t + d }'; }  # time_after <t> <dt>
