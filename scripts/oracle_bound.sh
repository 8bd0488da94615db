#!/usr/bin/env bash
# What a material could reach if it knew the held-out loads: symmat_optimize trained on exactly the
# loads the acceptance table measures (the scene's named loads and random:1001..1020), each
# weighted by its own asymmetry at s = 1 (--known_load_weights=asymmetry, so that each counts by
# its reduction), with one mode, no probes (bumps or smooth ones), no guards, no safeguard and a
# weak regularizer (w_r = 0.001), up to 1500 iterations. Its median is a bound in practice (not in theory: it
# minimizes the sum of A_i(s) / A_i(1), not the median) for any training of the same material
# model, so the gap to scripts/acceptance_table.sh's median is what generalization costs.
#   scripts/oracle_bound.sh [OUT_DIR] [SCENE...] [-- extra symmat_optimize flags...]
#   e.g. scripts/oracle_bound.sh out/oracle cuboid_5k -- --s_max=10   (stiffening allowed too)
# With the reports of scripts/acceptance_table.sh in DEFAULT_DIR (env, default out/acceptance_static)
# the table puts the default's held-out median beside the bound.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/table_scenes.sh
parse_table_args out/oracle STATIC_SCENES "$@"
bin=build/bin/symmat_optimize
[ -x "$bin" ] || { echo "build first: bash scripts/run_main.sh (or cmake --build build)"; exit 1; }
mkdir -p "$out"
for s in "${scenes[@]}"; do
  echo "== $s" >&2
  loads=$(python3 -c "import json, sys; print(','.join(json.load(open(sys.argv[1]))['loads'] + ['random:%d' % k for k in range(1001, 1021)]))" "scenes/$s.json")
  "$bin" --scene="scenes/$s.json" --progress=false --load="$loads" --train_on_loads=true --known_load_weights=asymmetry --num_held_out=0 \
    --num_forces=1 --num_probe_loads=0 --num_smooth_probe_loads=0 --weight_reg=0.001 --end_pull_guards=none --validation_loads=0 \
    --max_iterations=1500 --report="$out/$s.json" "${flags[@]}" > "$out/$s.log" 2>&1 ||
    { echo "symmat_optimize failed on $s, see $out/$s.log" >&2; exit 1; }
done
python3 benchmarks/acceptance/oracle_table.py "$out" "${DEFAULT_DIR:-out/acceptance_static}" "${scenes[@]}"
