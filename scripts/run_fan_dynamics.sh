#!/usr/bin/env bash
# The fan of the paper's Fig. 11: optimize stiffness and mass of scenes/fan_2k.json, then a
# 2-second co-rotational run (equal impulse on each blade, free vibration) with the unoptimized,
# stiffness-only and stiffness-plus-mass material. Writes the per-frame asymmetry CSVs, the marker
# trajectories and the plot into benchmarks/results/dynamics/ (the .pvd/.vtu series into
# out/fan_dynamics/, not committed).
set -euo pipefail
cd "$(dirname "$0")/.."
results=benchmarks/results/dynamics
work=out/fan_dynamics
mkdir -p "$results" "$work"
build/bin/symmat_optimize --scene=scenes/fan_2k.json --optimize_mass --progress=false \
  --output="$work/fan_2k_material.vtu" --report="$results/fan_2k_optimize_report.json" > "$work/optimize.log"
build/bin/symmat_simulate --scene=scenes/fan_2k.json --material="$work/fan_2k_material.vtu" \
  --variants=compare --scenario=impulse --model=corotational --duration=2 --frame_every=10 \
  --output_prefix="$work/fan" | tee "$results/fan_simulate_summary.txt"
bash scripts/plot_simulation.sh "$work/fan" "fan_2k, 2 s co-rotational, impulse then free vibration"
cp "$work"/fan_unoptimized.csv "$work"/fan_stiffness.csv "$work"/fan_stiffness_mass.csv "$results"/
cp "$work"/fan_asymmetry.png "$results"/fan_asymmetry.png
ls "$work"/*markers*.csv >/dev/null 2>&1 && cp "$work"/*markers*.csv "$results"/
echo "wrote $results"
