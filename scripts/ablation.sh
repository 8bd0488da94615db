#!/usr/bin/env bash
# Measures the engineering choices of the static step side by side (BUILD_NOTES.md, "Choices
# measured"): each configuration on each scene, held-out loads only, a fixed iteration budget.
# The training choices alone: every configuration runs without the end-pull guards, the smooth
# probe loads and the safeguard, which came later (extra flags after MAX_ITERATIONS are added to
# every run).
#   scripts/ablation.sh [OUT_DIR] [MAX_ITERATIONS] [extra symmat_optimize flags...]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/ablation}
iterations=${2:-200}
shift 2 || shift $#
extra=(--end_pull_guards=none --num_smooth_probe_loads=0 --validation_loads=0 "$@")
mkdir -p "$out"
bin=build/bin/symmat_optimize
scenes=(cuboid_5k cuboid_graded_5k cross_2k fan_2k fan5_3k bird_2k)
declare -A configs=(
  [paper]="--samples=boundary --force_model=nodal --num_probe_loads=0"
  [volume_density]="--samples=volume --force_model=density --num_probe_loads=0"
  [default]=""
  [mesh_samples]="--samples=mesh"
)
for name in paper volume_density default mesh_samples; do
  for s in "${scenes[@]}"; do
    "$bin" --scene="scenes/$s.json" --progress=false --max_iterations="$iterations" ${configs[$name]} "${extra[@]}" \
      --report="$out/${name}__$s.json" > "$out/${name}__$s.log" 2>&1 || echo "failed: $name $s" >&2
  done
done
python3 benchmarks/acceptance/ablation_table.py "$out" "${scenes[@]}"
