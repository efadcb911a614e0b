#!/usr/bin/env bash
# pfdem vs LIGGGHTS 3.8 (Debian package `liggghts`) on the same dense bed, one core each, in one
# run (issue 2 / docs/benchmarks.md). Installs LIGGGHTS if missing (scripts/setup.sh --with-peers).
#   benchmarks/run_dem_peer.sh [BUILD_DIR=build/release] [STEPS=3000]
# Bed: equal spheres d = 90 µm, ρ 1500, E 8.7 GPa, ν 0.3, μ 0.3 (the die3d material), fcc lattice
# at 0.999 d nearest-neighbour spacing (2D: hexagonal), walled box, gravity, Δt = 5e-9 s,
# Hertz + history tangential; 500 start-up steps, then STEPS timed steps. Both codes start from
# the same particles: the lattice points r + a·(i + basis) of dem_bed_bench, the lowest layer
# touching the floor and the first rows the x and y walls. (Until 2026-12-20 the LIGGGHTS bed
# skipped the points on those three faces, 18252 of the 19200 spheres, and stood a/2 off the
# walls and the floor, so it sprang apart freely and its contacts were gone by step 1000 while
# pfdem's confined bed kept 1.15 per particle over the window: not the same workload.)
# LIGGGHTS's contacts are counted in a second, untimed run (compute contact/atom every 100 steps).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
steps=${2:-3000}
command -v liggghts >/dev/null || scripts/setup.sh --with-peers
cmake --build "$build" --target dem_bed_bench >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

liggghts_input() {  # dim nx ny nz count_contacts(0|1)
  local dim=$1 nx=$2 ny=$3 nz=$4 count=$5
  python3 - "$dim" "$nx" "$ny" "$nz" "$steps" "$count" <<'PY'
import math, sys
dim, nx, ny, nz, steps, count = map(int, sys.argv[1:])
d = 90e-6; r = d / 2; s = 0.999 * d
if dim == 3:
    a = math.sqrt(2) * s
    hi = (a * nx + r, a * ny + r, a * nz * 2)
    lattice = f"lattice custom {a} a1 1 0 0 a2 0 1 0 a3 0 0 1 basis 0 0 0 basis 0.5 0.5 0 basis 0.5 0 0.5 basis 0 0.5 0.5 origin 0 0 0"
    atoms = f"region bed block 0 {a * nx - 1e-12} 0 {a * ny - 1e-12} 0 {a * nz - 1e-12} units box"
    shift = f"displace_atoms all move {r} {r} {r} units box"
    walls = "\n".join(f"fix w{k} all wall/gran model hertz tangential history primitive type 1 {p} {v}"
                      for k, (p, v) in enumerate([("xplane", 0), ("xplane", hi[0]), ("yplane", 0), ("yplane", hi[1]), ("zplane", 0), ("zplane", hi[2])]))
    box = f"region domain block 0 {hi[0]} 0 {hi[1]} 0 {hi[2]} units box"
    gravity = "fix gravi all gravity 9.81 vector 0.0 0.0 -1.0"
    extra = ""
else:
    dy = s * math.sqrt(3) / 2
    hi = (s * (nx + 0.5) + r, dy * ny * 2)
    lattice = f"lattice custom {s} a1 1 0 0 a2 0 {2 * dy / s} 0 a3 0 0 1 basis 0 0 0 basis 0.5 0.5 0 origin 0 0 0"
    atoms = f"region bed block 0 {s * nx - 1e-12} 0 {dy * ny - 1e-12} -{r} {r} units box"
    shift = f"displace_atoms all move {r} {r} 0 units box"
    walls = "\n".join(f"fix w{k} all wall/gran model hertz tangential history primitive type 1 {p} {v}"
                      for k, (p, v) in enumerate([("xplane", 0), ("xplane", hi[0]), ("yplane", 0), ("yplane", hi[1])]))
    box = f"region domain block 0 {hi[0]} 0 {hi[1]} -{d} {d} units box"
    gravity = "fix gravi all gravity 9.81 vector 0.0 -1.0 0.0"
    extra = "fix twod all enforce2d"
print(f"""atom_style granular
atom_modify map array
boundary f f {'f' if dim == 3 else 'p'}
newton off
communicate single vel yes
units si
hard_particles yes
dimension {dim}
{box}
create_box 1 domain
neighbor {0.1 * d} bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 8.7e9
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.9
fix m4 all property/global coefficientFriction peratomtypepair 1 0.3
pair_style gran model hertz tangential history
pair_coeff * *
timestep 5e-9
{lattice}
{atoms}
create_atoms 1 region bed
{shift}
set group all diameter {d} density 1500
{walls}
{gravity}
fix integr all nve/sphere
{extra}
{"compute touching all contact/atom" if count else ""}
{"compute contacts all reduce sum c_touching" if count else ""}
{"thermo_style custom step atoms c_contacts" if count else ""}
thermo {100 if count else 1000}
run 500
run {steps}
""")
PY
}

compare() {  # dim nx ny nz
  liggghts_input "$@" 0 > "$work/in.bed$1"
  liggghts_input "$@" 1 > "$work/in.count$1"
  (cd "$work" && taskset -c 0 liggghts -in "in.bed$1" -log "log$1" -echo none -screen none) || true
  (cd "$work" && liggghts -in "in.count$1" -log "count$1" -echo none -screen none) || true
  local loop atoms
  loop=$(grep "Loop time" "$work/log$1" | tail -1)
  atoms=$(echo "$loop" | sed -E 's/.* with ([0-9]+) atoms.*/\1/')
  local seconds; seconds=$(echo "$loop" | awk '{print $4}')
  local pairs; pairs=$(grep -A3 "Neighbor list info\|Total # of neighbors" "$work/log$1" | grep "Ave neighs/atom" | tail -1 | awk '{print $4}')
  local lig; lig=$(python3 -c "print($atoms * $steps / $seconds)")
  # Mean contacts per particle over the timed steps' samples (contact/atom counts each contact
  # at both its particles), trapezoidal over the samples of the second run command.
  local contacts; contacts=$(awk -v n="$atoms" '/^ *Step/ {run++; next} /Loop time/ {next}
      run == 2 && $1 ~ /^[0-9]+$/ {c[k++] = $3}
      END {s = 0; for (i = 1; i < k; ++i) s += (c[i] + c[i - 1]) / 2; printf "%.2f", s / (k - 1) / 2 / n}' "$work/count$1")
  echo "LIGGGHTS ${1}D bed: $atoms atoms, ${pairs:-?} neighbour pairs/atom, ${contacts} contacts/atom (mean over the timed steps, sampled every 100), $steps steps in $seconds s: $lig particle-steps/s"
  local line; line=$(taskset -c 0 "$build/bin/dem_bed_bench" "$@" 500 "$steps" 1 | grep "particle-steps/s")
  echo "$line"
  local ours; ours=$(echo "$line" | sed -E 's/.*: ([0-9.e+]+) particle-steps\/s.*/\1/')
  local our_contacts; our_contacts=$(echo "$line" | sed -E 's/.* ([0-9.]+) contacts\/particle.*/\1/')
  python3 -c "print('pfdem / LIGGGHTS ($1D) = %.2f' % ($ours / $lig))"
  # A rate ratio compares codes only on the same work: say so when the beds' contacts differ.
  python3 -c "
a, b = $atoms, $(echo "$line" | sed -E 's/pfdem .D bed: ([0-9]+) particles.*/\1/')
c, d = ${contacts:-0}, $our_contacts
if a != b or not (0.9 <= c / max(d, 1e-9) <= 1.1):
    print(f'WARNING: not the same workload ({a} vs {b} particles, {c} vs {d} contacts per particle)')"
}

compare 3 20 20 12
compare 2 140 140 1
