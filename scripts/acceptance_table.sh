#!/usr/bin/env bash
# Runs symmat_optimize with its defaults on the shipped scenes and prints a held-out table of the
# README (loads that training never used: the named loads and 20 random smooth symmetric loads).
#   scripts/acceptance_table.sh [OUT_DIR] [extra symmat_optimize flags...]          static step
#   scripts/acceptance_table.sh --mass [OUT_DIR] [extra symmat_optimize flags...]   mass step:
#       what the mass scale r alone changes in the rest-state accelerations (issue 5's measures)
set -euo pipefail
cd "$(dirname "$0")/.."
mode=static
if [[ ${1:-} == --mass ]]; then mode=mass; shift; fi
out=${1:-out/acceptance_$mode}
shift || true
mkdir -p "$out"
bin=build/bin/symmat_optimize
[ -x "$bin" ] || { echo "build first: bash scripts/run_main.sh (or cmake --build build)"; exit 1; }
if [[ $mode == static ]]; then
  scenes=(cuboid_1k cuboid_5k cuboid_graded_5k cross_2k cross_6k fan_2k fan_6k fan5_3k bird_2k bird_6k star3_graded_2k star6_graded_4k
          gear5_graded_5k gear5_dihedral_5k bracket_graded_3k star7_tilted_4k bracket_oblique_2k star2_graded_3k star8_graded_7k cuboid_bridge_5k
          dumbbell_tetgen_4k wheel3_graded_3k prop4_pitched_4k star12_graded_6k cuboid_graded10_4k plate_d2_5k flange6_5k character_5k
          rotor9_ball_5k yoke_refined_6k star24_graded_12k)
  flags=()
  summarize=benchmarks/acceptance/summarize.py
else
  scenes=(cuboid_1k cuboid_graded_5k cross_2k fan_2k fan5_3k bird_2k star3_graded_2k star6_graded_4k gear5_graded_5k
          bracket_graded_3k bracket_oblique_2k)
  flags=(--optimize_mass)
  summarize=benchmarks/acceptance/summarize_mass.py
fi
for s in "${scenes[@]}"; do
  echo "== $s" >&2
  "$bin" --scene="scenes/$s.json" --progress=false --report="$out/$s.json" "${flags[@]}" "$@" > "$out/$s.log" 2>&1 ||
    { echo "symmat_optimize failed on $s, see $out/$s.log" >&2; exit 1; }
done
python3 "$summarize" "$out" "${scenes[@]}"
