#!/usr/bin/env bash
# Runs symmat_optimize with its defaults on the shipped scenes and prints a held-out table of the
# README (loads that training never used: the named loads and 20 random smooth symmetric loads).
#   scripts/acceptance_table.sh [OUT_DIR] [extra symmat_optimize flags...]          static step
#   scripts/acceptance_table.sh --mass [OUT_DIR] [extra symmat_optimize flags...]   mass step:
#       what the mass scale r alone changes in the rest-state accelerations (issue 5's measures)
# SYMMAT_TABLE_SCENES="scene scene ..." replaces the table's scene list (scripts/table_scenes.sh),
# e.g. to measure the mass step on scenes its defaults were not chosen on.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/table_scenes.sh
mode=static
if [[ ${1:-} == --mass ]]; then mode=mass; shift; fi
out=${1:-out/acceptance_$mode}
shift || true
mkdir -p "$out"
bin=build/bin/symmat_optimize
[ -x "$bin" ] || { echo "build first: bash scripts/run_main.sh (or cmake --build build)"; exit 1; }
if [[ $mode == static ]]; then
  scenes=("${STATIC_SCENES[@]}")
  flags=()
  summarize=benchmarks/acceptance/summarize.py
else
  scenes=("${MASS_SCENES[@]}")
  flags=(--optimize_mass)
  summarize=benchmarks/acceptance/summarize_mass.py
fi
if [ -n "${SYMMAT_TABLE_SCENES:-}" ]; then read -ra scenes <<< "$SYMMAT_TABLE_SCENES"; fi
for s in "${scenes[@]}"; do
  echo "== $s" >&2
  "$bin" --scene="scenes/$s.json" --progress=false --report="$out/$s.json" "${flags[@]}" "$@" > "$out/$s.log" 2>&1 ||
    { echo "symmat_optimize failed on $s, see $out/$s.log" >&2; exit 1; }
done
python3 "$summarize" "$out" "${scenes[@]}"
