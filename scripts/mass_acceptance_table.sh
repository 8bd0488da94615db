#!/usr/bin/env bash
# Runs symmat_optimize --optimize_mass with its defaults on the shipped scenes and prints the mass
# table of the README: what the mass scale r alone changes in the rest-state accelerations of
# loads training never used (issue 5's acceptance measures).
#   scripts/mass_acceptance_table.sh [OUT_DIR] [extra symmat_optimize flags...]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/mass_acceptance}
shift || true
mkdir -p "$out"
bin=build/bin/symmat_optimize
[ -x "$bin" ] || { echo "build first: bash scripts/run_main.sh (or cmake --build build)"; exit 1; }
scenes=(cuboid_1k cuboid_graded_5k cross_2k fan_2k fan5_3k bird_2k)
for s in "${scenes[@]}"; do
  echo "== $s" >&2
  "$bin" --scene="scenes/$s.json" --optimize_mass --progress=false --report="$out/$s.json" "$@" > "$out/$s.log" 2>&1 ||
    { echo "symmat_optimize failed on $s, see $out/$s.log" >&2; exit 1; }
done
python3 benchmarks/acceptance/summarize_mass.py "$out" "${scenes[@]}"
