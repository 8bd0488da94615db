#!/usr/bin/env bash
# Runs symmat_optimize with its defaults on the shipped scenes and prints the held-out table of
# the README (named loads and 20 random smooth symmetric loads, none used in training).
#   scripts/acceptance_table.sh [OUT_DIR] [extra symmat_optimize flags...]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/acceptance}
shift || true
mkdir -p "$out"
bin=build/bin/symmat_optimize
[ -x "$bin" ] || { echo "build first: bash scripts/run_main.sh (or cmake --build build)"; exit 1; }
scenes=(cuboid_1k cuboid_5k cuboid_graded_5k cross_2k cross_6k fan_2k fan_6k fan5_3k bird_2k bird_6k star3_graded_2k)
for s in "${scenes[@]}"; do
  echo "== $s" >&2
  "$bin" --scene="scenes/$s.json" --progress=false --report="$out/$s.json" "$@" > "$out/$s.log" 2>&1 ||
    { echo "symmat_optimize failed on $s, see $out/$s.log" >&2; exit 1; }
done
python3 benchmarks/acceptance/summarize.py "$out" "${scenes[@]}"
