#!/usr/bin/env bash
# The acceptance check's situation, reproduced: meshes the project has never seen (gmsh run on
# the committed .geo scripts with other sizes and jitters than any committed mesh), the defaults of
# symmat_optimize with flags only (no scene file), and loads no part of the pipeline ever used
# (random:7001..7020 and field:7101..7110: training, validation, guards and the tables use seeds
# below 3000), measured by symmat_eval from the written .vtu, the file an independent FEM would
# read. Prints one row per case: the optimizer's own held-out median, and the fresh loads' median,
# worst and count worse.
#   scripts/fresh_mesh_check.sh [OUT_DIR] [-- extra symmat_optimize flags...]   (about a minute)
#   e.g. scripts/fresh_mesh_check.sh out/fresh_mass -- --optimize_mass   (adds the mass step's
#   table: issue 5's measures on the same meshes)
set -euo pipefail
cd "$(dirname "$0")/.."
out=out/fresh_mesh_check
if [ $# -gt 0 ] && [ "$1" != "--" ]; then out=$1; shift; fi
[ $# -gt 0 ] && shift
flags=("$@")
mkdir -p "$out"
bin=build/bin
[ -x "$bin/symmat_optimize" ] || { echo "build first: bash scripts/run_main.sh (or cmake --build build)"; exit 1; }
loads=$(python3 -c "print(','.join(['random:%d' % k for k in range(7001, 7021)] + ['field:%d' % k for k in range(7101, 7111)]))")

# name | .geo | gmsh -setnumber pairs | symmetry | fixed region | named loads
CASES=(
  "cross_j5k|cross|h 0.17 jitter 0.23|cyclic:0,0,0:0,0,1:4|cylinder:0,0,0:0,0,1:0.5|down_ends,spin"
  "fan5_3k_h015|fan5|h 0.15|cyclic:0,0,0:0,0,1:5|cylinder:0,0,0:0,0,1:0.35|down_ends,spin,outward"
  "fan_4k_h012|fan|h 0.12|cyclic:0,0,0:0,0,1:4|cylinder:0,0,0:0,0,1:0.35|down_ends,spin,outward"
  "cuboid_j4k_slab03|cuboid|h 0.19 jitter 0.2|reflection:0,0,0:1,0,0|slab:0,0,0:1,0,0:0.3|down_ends,outward"
  "cuboid_j4k_slab05|cuboid|h 0.19 jitter 0.2|reflection:0,0,0:1,0,0|slab:0,0,0:1,0,0:0.5|down_ends,outward"
  "bird_4k_h013|bird|h 0.13|reflection:0,0,0:1,0,0|slab:0,0,0:1,0,0:0.35|down_ends,gravity,outward"
  "gear5_graded_h012|gear5_graded|h 0.12|cyclic:0,0,0:0,0,1:5|cylinder:0,0,0:0,0,1:0.3|down_ends,spin,outward"
  "star8_graded_h01|star8_graded|h 0.1|cyclic:0,0,0:0,0,1:8|cylinder:0,0,0:0,0,1:0.3|down_ends,spin,outward"
  "cuboid_graded_h015|cuboid_graded|h 0.15|reflection:0,0,0:1,0,0|slab:0,0,0:1,0,0:0.3|down_ends,outward"
  "star3_graded_h01|star3_graded|h 0.1|cyclic:0,0,0:0,0,1:3|cylinder:0,0,0:0,0,1:0.3|down_ends,spin,outward"
)
names=()
for c in "${CASES[@]}"; do
  IFS='|' read -r name geo numbers symmetry fix named <<< "$c"
  echo "== $name" >&2
  setnumbers=()
  read -ra pairs <<< "$numbers"
  for ((k = 0; k < ${#pairs[@]}; k += 2)); do setnumbers+=(-setnumber "${pairs[k]}" "${pairs[k + 1]}"); done
  gmsh -3 -nt 1 "${setnumbers[@]}" "scenes/$geo.geo" -o "$out/$name.msh" > "$out/$name.gmsh.log" 2>&1 ||
    { echo "gmsh failed on $name, see $out/$name.gmsh.log" >&2; exit 1; }
  scene=(--mesh="$out/$name.msh" --symmetry="$symmetry" --fix="$fix")
  "$bin/symmat_optimize" "${scene[@]}" --load="$named" --progress=false --output="$out/$name.vtu" \
    --report="$out/$name.json" "${flags[@]}" > "$out/$name.log" 2>&1 ||
    { echo "symmat_optimize failed on $name, see $out/$name.log" >&2; exit 1; }
  "$bin/symmat_eval" "${scene[@]}" --load="$loads" --report="$out/$name.before.json" > /dev/null
  "$bin/symmat_eval" "${scene[@]}" --load="$loads" --material="$out/$name.vtu" \
    --report="$out/$name.after.json" > /dev/null
  names+=("$name")
done
python3 benchmarks/acceptance/fresh_mesh_table.py "$out" "${names[@]}"
if [[ " ${flags[*]} " == *" --optimize_mass "* ]]; then
  echo
  python3 benchmarks/acceptance/summarize_mass.py "$out" "${names[@]}"
fi
