#!/usr/bin/env bash
# What the optimized material costs in accuracy, against what it buys in symmetry: for each scene
# and regularizer weight, symmat_optimize, then symmat_eval on its held-out loads with
# --reference_mesh, a finer mesh of the same part: for the cuboids (the same box serves the three)
# and the cross an exactly symmetric one, a meshed piece reflected into the whole, which also
# gives the floor of the measurement.
#   scripts/accuracy_study.sh [OUT_DIR] [WEIGHTS]     e.g. scripts/accuracy_study.sh out/accuracy "0.1 1"
# Prints a Markdown table (benchmarks/acceptance/accuracy_table.py). Needs gmsh and python3.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/accuracy}
weights=${2:-0.1 0.3 1 3}
mkdir -p "$out/meshes"
for b in symmat_optimize symmat_eval; do
  [ -x "build/bin/$b" ] || { echo "build first: bash scripts/run_main.sh (or cmake --build build)"; exit 1; }
done
GMSH=${GMSH:-gmsh}

# scene, reference mesh (built below if missing), its .geo, its h, and the planes that reflect the
# meshed piece into the whole part (benchmarks/scripts/mirror_mesh.py; "-": the .geo is the part)
references=(
  "cuboid_5k        $out/meshes/cuboid_mirror_h0.06.mesh benchmarks/scenes/cuboid_half.geo  0.06   x"
  "cuboid_bridge_5k $out/meshes/cuboid_mirror_h0.06.mesh benchmarks/scenes/cuboid_half.geo  0.06   x"
  "cuboid_graded_5k $out/meshes/cuboid_mirror_h0.06.mesh benchmarks/scenes/cuboid_half.geo  0.06   x"
  "cross_6k         $out/meshes/cross_sym_h0.06.mesh     benchmarks/scenes/cross_eighth.geo 0.06   xy,x,y"
  "fan_6k           $out/meshes/fan_h0.0326.msh          scenes/fan.geo                     0.0326 -"
  "bird_6k          $out/meshes/bird_h0.0406.msh         scenes/bird.geo                    0.0406 -"
)
scenes=()
for row in "${references[@]}"; do
  read -r scene ref geo h planes <<<"$row"
  scenes+=("$scene")
  if [[ ! -f $ref ]]; then
    echo "== reference mesh $ref" >&2
    if [[ $planes != - ]]; then  # an exactly symmetric mesh: the piece, reflected
      "$GMSH" -3 -nt 1 -setnumber h "$h" "$geo" -o "$out/meshes/piece.msh" >"$out/meshes/gmsh.log" 2>&1
      python3 benchmarks/scripts/mirror_mesh.py "$out/meshes/piece.msh" "$ref" --planes "$planes" >&2
    else
      "$GMSH" -3 -nt 1 -setnumber h "$h" "$geo" -o "$ref" >"$out/meshes/gmsh.log" 2>&1
    fi
  fi
  for w in $weights; do
    run="$out/${scene}_w$w"
    echo "== $scene --weight_reg=$w" >&2
    build/bin/symmat_optimize --scene="scenes/$scene.json" --weight_reg="$w" --progress=false \
      --output="$run.vtu" --report="$run.json" >"$run.log" 2>&1 ||
      { echo "symmat_optimize failed, see $run.log" >&2; exit 1; }
    loads=$(python3 -c "import json,sys; print(','.join(json.load(open(sys.argv[1]))['loads']))" "$run.json")
    for material in unscaled optimized; do
      flag=()
      [[ $material == optimized ]] && flag=(--material="$run.vtu")
      [[ $material == unscaled && -f "$out/${scene}_unscaled_ref.json" ]] && continue
      target="$out/${scene}_w${w}_ref.json"
      [[ $material == unscaled ]] && target="$out/${scene}_unscaled_ref.json"
      build/bin/symmat_eval --scene="scenes/$scene.json" "${flag[@]}" --load="$loads" \
        --reference_mesh="$ref" --report="$target" >"$target.log" 2>&1 ||
        { echo "symmat_eval failed, see $target.log" >&2; exit 1; }
    done
  done
done
python3 benchmarks/acceptance/accuracy_table.py "$out" "$weights" "${scenes[@]}"
